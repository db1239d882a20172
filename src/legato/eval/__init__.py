"""Evaluation of runs (the ``sim`` extra for plots): metrics against references with ground
truth (:mod:`legato.eval.metrics`), the run summary (:mod:`legato.eval.summary`) and plots
(:mod:`legato.eval.plots`)."""
