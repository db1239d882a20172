"""The docs' picture of the web viewer: `legato run --web` trotting on HyQ, seen in headless
Chromium (Debian's chromium), written to docs/web-viewer.png.

    python scripts/web_screenshot.py [--out docs/web-viewer.png] [--robot hyq]
"""
from __future__ import annotations

import argparse
import subprocess
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))
from chromium import Browser, free_port, wait_port  # noqa: E402


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default="docs/web-viewer.png")
    ap.add_argument("--robot", default="hyq")
    ap.add_argument("--walk", type=float, default=6.0, help="seconds of trotting before the picture")
    args = ap.parse_args()
    port = free_port()
    proc = subprocess.Popen([sys.executable, "-m", "legato.cli", "run", "--web", "--robot", args.robot, "--port",
                             str(port), "--vx", "0.3", "--yaw-rate", "0.2", "--walk-start", "1.0"])
    browser = None
    try:
        wait_port(port, 120, proc)
        browser = Browser(f"http://127.0.0.1:{port}/", width=1280, height=800)
        browser.wait_for("document.body && document.body.innerText.includes('mode walking')", 90)
        time.sleep(args.walk)
        browser.js("document.querySelectorAll('.mantine-Notification-closeButton').forEach(b => b.click())")
        browser.js("(() => { const l = [...document.querySelectorAll('label')].find(l => l.textContent.trim() == "
                   "'pause'); document.getElementById(l.htmlFor).click(); })()")
        time.sleep(2.0)
        _, png = browser.screenshot()
        Path(args.out).write_bytes(png)
        print(f"wrote {args.out}")
    finally:
        if browser is not None:
            browser.close()
        proc.terminate()
        proc.wait(30)
    return 0


if __name__ == "__main__":
    sys.exit(main())
