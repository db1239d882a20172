"""Former settings that reproducers need: a test that shows a fall and its fix keeps the conditions
of the fall, and says so."""
import dataclasses

from legato.robots import load_profile


def hyq_trot_08():
    """HyQ's profile with its trot's former 0.8 s cycle (0.6 s since 2026-12-24: README, "HyQ's 0.6 s
    trot"): the falls the older reproducers show came from the longer stance sweep."""
    p = load_profile("hyq")
    gaits = {name: dict(spec) for name, spec in p.gaits.items()}
    gaits["trot"]["cycle_time"] = 0.8
    return dataclasses.replace(p, gaits=gaits)


#: The torque limits' release on the first tick of a large odometry error (confirmed over 0.05 s
#: since 2026-12-24: README, "A release is confirmed over 0.05 s"): older reproducers' falls and
#: contrasts were measured with it.
RELEASE_UNCONFIRMED = {"torque_limits_release_confirm_time": 0.0}
