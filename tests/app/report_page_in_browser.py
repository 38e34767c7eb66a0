#!/usr/bin/env python3
"""A user's report page as a browser shows it: `auvsim run` on a short cut of the quick-start
world (frames, video, plots, report), then headless Chromium opens runs' report.html and every
plot and the video must load, with no console error and a page that is not blank.

    report_page_in_browser.py AUVSIM_BINARY WORLD OUT_DIR
"""

import pathlib
import subprocess
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1] / "support"))
import check_page  # noqa: E402


def main():
    if len(sys.argv) != 4:
        print(__doc__, file=sys.stderr)
        return 2
    auvsim, world, out = sys.argv[1], sys.argv[2], pathlib.Path(sys.argv[3])
    # Four simulated seconds at 320x240 keep the run to a few seconds; the page is the same.
    run = subprocess.run([auvsim, "run", world, "--out", str(out), "--quiet",
                          "--set", "mission.duration=4", "--width", "320", "--height", "240"],
                         capture_output=True, text=True)
    if run.returncode not in (0, 1):  # 1 = an expectation of the full-length world failed
        print(f"auvsim run exited {run.returncode}:\n{run.stderr}", file=sys.stderr)
        return 1
    page = out / "report.html"
    plots = sorted((out / "plots").glob("*.png"))
    if not page.is_file() or not plots or not (out / "video.mp4").is_file():
        print(f"run folder {out} lacks report.html, plots or video.mp4:\n{run.stderr}",
              file=sys.stderr)
        return 1
    failures = check_page.check_page(page, screenshot=out / "report_screenshot.png",
                                     min_images=len(plots), min_videos=1)
    for failure in failures:
        print(f"{page}: {failure}", file=sys.stderr)
    if not failures:
        print(f"{page}: {len(plots)} plots and the video load, no console errors")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
