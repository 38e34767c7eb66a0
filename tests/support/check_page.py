#!/usr/bin/env python3
"""Opens an HTML page of the project in Debian's headless Chromium and checks it as a reader
would see it: no console errors or uncaught exceptions, every <img> decoded (naturalWidth > 0),
every <video> able to play its source (readyState >= HAVE_CURRENT_DATA, no media error), and a
screenshot of the page that is not one flat colour.

Talks the Chrome DevTools Protocol over --remote-debugging-pipe (NUL-terminated JSON messages,
commands on fd 3, replies and events on fd 4), so the Python standard library is enough.

    check_page.py PAGE.html [--screenshot OUT.png] [--min-images N] [--min-videos N]

Exit 0 when every check passes, 1 with one line per failure, 2 on bad arguments or when
Chromium cannot be started. Importable: check_page(path, ...) returns the list of failures.
"""

import argparse
import base64
import fcntl
import json
import os
import pathlib
import select
import shutil
import struct
import subprocess
import sys
import tempfile
import time
import zlib

# Waits until every image finished (loaded or failed) and every video either has a frame or
# reports an error, then describes what the reader got.
_MEDIA_STATE_JS = r"""
(async () => {
  const deadline = Date.now() + %d;
  const settled = () =>
    [...document.images].every(i => i.complete) &&
    [...document.querySelectorAll('video')].every(v => v.readyState >= 2 || v.error);
  while (!settled() && Date.now() < deadline) await new Promise(r => setTimeout(r, 50));
  return JSON.stringify({
    images: [...document.images].map(i => ({src: i.getAttribute('src'), w: i.naturalWidth})),
    videos: [...document.querySelectorAll('video')].map(v => ({
      src: v.getAttribute('src'), ready: v.readyState, error: v.error ? v.error.code : 0,
      w: v.videoWidth})),
    height: Math.ceil(document.documentElement.scrollHeight),
  });
})()
"""


class PageCheckError(Exception):
    """Chromium could not be started or stopped answering."""


class _Devtools:
    """One Chromium process and its DevTools pipe."""

    def __init__(self, chromium, width, height):
        self._profile = tempfile.mkdtemp(prefix="check_page_")
        to_child_r, self._to_child = os.pipe()
        self._from_child, from_child_w = os.pipe()
        # The child must see the pipe ends exactly as fds 3 and 4; park them above both first so
        # that dup2 cannot overwrite one with the other. dup2 leaves 3 and 4 inheritable while
        # every other descriptor Python made is close-on-exec, so close_fds must stay off (it
        # would close 3 and 4 after preexec_fn).
        high_r = fcntl.fcntl(to_child_r, fcntl.F_DUPFD_CLOEXEC, 10)
        high_w = fcntl.fcntl(from_child_w, fcntl.F_DUPFD_CLOEXEC, 10)
        for fd in (to_child_r, from_child_w):
            os.close(fd)

        def place_pipe_fds():
            os.dup2(high_r, 3)
            os.dup2(high_w, 4)

        args = [chromium, "--headless", "--remote-debugging-pipe", "--no-first-run",
                "--no-default-browser-check", "--disable-extensions", "--disable-sync",
                "--disable-background-networking", "--disable-component-update",
                "--mute-audio", "--hide-scrollbars", f"--user-data-dir={self._profile}",
                f"--window-size={width},{height}", "about:blank"]
        if os.geteuid() == 0:
            args.insert(1, "--no-sandbox")  # Chromium refuses to run its sandbox as root
        self._log = open(os.path.join(self._profile, "chromium.log"), "w+b")
        try:
            self._process = subprocess.Popen(
                args, stdin=subprocess.DEVNULL, stdout=self._log, stderr=self._log,
                close_fds=False, preexec_fn=place_pipe_fds)
        except OSError as e:
            raise PageCheckError(f"cannot start {chromium}: {e}") from e
        finally:
            os.close(high_r)
            os.close(high_w)
        self._buffer = b""
        self._next_id = 0
        self.events = []

    def close(self):
        try:
            self._process.terminate()
            self._process.wait(timeout=10)
        except subprocess.TimeoutExpired:
            self._process.kill()
            self._process.wait()
        for fd in (self._to_child, self._from_child):
            os.close(fd)
        self._log.close()
        shutil.rmtree(self._profile, ignore_errors=True)

    def chromium_log(self):
        self._log.flush()
        self._log.seek(0)
        return self._log.read().decode(errors="replace")[-2000:]

    def _read_message(self, deadline):
        while b"\0" not in self._buffer:
            remaining = deadline - time.monotonic()
            if remaining <= 0:
                raise PageCheckError("Chromium did not answer in time")
            ready, _, _ = select.select([self._from_child], [], [], remaining)
            if not ready:
                continue
            chunk = os.read(self._from_child, 1 << 20)
            if not chunk:
                raise PageCheckError("Chromium closed the DevTools pipe:\n" + self.chromium_log())
            self._buffer += chunk
        message, self._buffer = self._buffer.split(b"\0", 1)
        return json.loads(message)

    def call(self, method, params=None, session=None, timeout=30.0):
        self._next_id += 1
        message = {"id": self._next_id, "method": method, "params": params or {}}
        if session:
            message["sessionId"] = session
        os.write(self._to_child, json.dumps(message).encode() + b"\0")
        deadline = time.monotonic() + timeout
        while True:
            reply = self._read_message(deadline)
            if reply.get("id") == self._next_id:
                if "error" in reply:
                    raise PageCheckError(f"{method}: {reply['error'].get('message')}")
                return reply.get("result", {})
            self.events.append(reply)

    def wait_event(self, method, session, timeout):
        deadline = time.monotonic() + timeout
        for event in self.events:
            if event.get("method") == method and event.get("sessionId") == session:
                return event
        while True:
            event = self._read_message(deadline)
            self.events.append(event)
            if event.get("method") == method and event.get("sessionId") == session:
                return event


def _png_pixels(data):
    """Decodes an 8-bit, non-interlaced RGB or RGBA PNG (what Chromium's screenshots are) into
    (width, height, channels, rows of bytes)."""
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise ValueError("screenshot is not a PNG")
    pos, idat, header = 8, b"", None
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            header = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    width, height, depth, colour, _, _, interlace = header
    if depth != 8 or colour not in (2, 6) or interlace:
        raise ValueError(f"unsupported screenshot PNG (depth {depth}, colour type {colour})")
    channels = 3 if colour == 2 else 4
    raw = zlib.decompress(idat)
    stride = width * channels
    rows, previous = [], bytearray(stride)
    for y in range(height):
        kind = raw[y * (stride + 1)]
        row = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for x in range(stride):
            a = row[x - channels] if x >= channels else 0
            b = previous[x]
            c = previous[x - channels] if x >= channels else 0
            if kind == 1:
                row[x] = (row[x] + a) & 255
            elif kind == 2:
                row[x] = (row[x] + b) & 255
            elif kind == 3:
                row[x] = (row[x] + (a + b) // 2) & 255
            elif kind == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                row[x] = (row[x] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(bytes(row))
        previous = row
    return width, height, channels, rows


def _distinct_colours(png, limit=64):
    """How many distinct RGB colours the screenshot has (counted up to `limit`)."""
    width, height, channels, rows = _png_pixels(png)
    colours = set()
    for row in rows:
        for x in range(0, width * channels, channels):
            colours.add(row[x:x + 3])
            if len(colours) >= limit:
                return len(colours)
    return len(colours)


def _console_failures(events, session):
    failures = []
    for event in events:
        if event.get("sessionId") != session:
            continue
        method, params = event.get("method"), event.get("params", {})
        if method == "Runtime.consoleAPICalled" and params.get("type") in ("error", "assert"):
            text = " ".join(str(a.get("value", a.get("description", ""))) for a in params["args"])
            failures.append(f"console.{params['type']}: {text}")
        elif method == "Runtime.exceptionThrown":
            details = params.get("exceptionDetails", {})
            text = details.get("exception", {}).get("description") or details.get("text")
            failures.append(f"uncaught exception: {text}")
        elif method == "Log.entryAdded" and params.get("entry", {}).get("level") == "error":
            entry = params["entry"]
            failures.append(f"console error ({entry.get('source')}): {entry.get('text')} "
                            f"{entry.get('url', '')}".rstrip())
    return failures


def check_page(page, screenshot=None, min_images=0, min_videos=0, timeout=30.0,
               chromium="chromium", width=1280, height=900):
    """Returns the list of failures (empty = the page passed). Raises PageCheckError when
    Chromium cannot be run."""
    page = pathlib.Path(page).resolve()
    if not page.is_file():
        return [f"{page}: no such file"]
    browser = _Devtools(chromium, width, height)
    try:
        targets = browser.call("Target.getTargets")["targetInfos"]
        target = next(t["targetId"] for t in targets if t["type"] == "page")
        session = browser.call("Target.attachToTarget",
                               {"targetId": target, "flatten": True})["sessionId"]
        for domain in ("Page", "Runtime", "Log"):
            browser.call(f"{domain}.enable", session=session)
        browser.call("Page.navigate", {"url": page.as_uri()}, session=session)
        browser.wait_event("Page.loadEventFired", session, timeout)
        state_js = _MEDIA_STATE_JS % int(timeout * 1000)
        result = browser.call("Runtime.evaluate", {"expression": state_js, "awaitPromise": True,
                                                   "returnByValue": True},
                              session=session, timeout=timeout + 5)
        if "exceptionDetails" in result:
            raise PageCheckError(f"media check script failed: {result['exceptionDetails']}")
        state = json.loads(result["result"]["value"])
        # The blank check decodes in pure Python, so it looks at the whole page at a quarter of
        # its size; the screenshot kept for people is full size.
        page_clip = {"x": 0, "y": 0, "width": width, "height": max(state["height"], 1)}
        small = browser.call("Page.captureScreenshot",
                             {"format": "png", "captureBeyondViewport": True,
                              "clip": dict(page_clip, scale=0.25)},
                             session=session, timeout=timeout)
        if screenshot:
            full = browser.call("Page.captureScreenshot",
                                {"format": "png", "captureBeyondViewport": True,
                                 "clip": dict(page_clip, scale=1)},
                                session=session, timeout=timeout)
            pathlib.Path(screenshot).write_bytes(base64.b64decode(full["data"]))
        # Events that arrived while the screenshot was taken count too.
        failures = _console_failures(browser.events, session)
    finally:
        browser.close()

    for image in state["images"]:
        if image["w"] <= 0:
            failures.append(f"image did not load: {image['src']}")
    for video in state["videos"]:
        if video["error"] or video["ready"] < 2 or video["w"] <= 0:
            failures.append(f"video cannot play: {video['src']} (readyState {video['ready']}, "
                            f"MediaError code {video['error']})")
    if len(state["images"]) < min_images:
        failures.append(f"{len(state['images'])} images on the page, expected at least "
                        f"{min_images}")
    if len(state["videos"]) < min_videos:
        failures.append(f"{len(state['videos'])} videos on the page, expected at least "
                        f"{min_videos}")
    colours = _distinct_colours(base64.b64decode(small["data"]))
    if colours < 2:
        failures.append("screenshot is blank (one colour)")
    return failures


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("page", help="HTML file to open")
    parser.add_argument("--screenshot", help="write the full-page screenshot here")
    parser.add_argument("--min-images", type=int, default=0)
    parser.add_argument("--min-videos", type=int, default=0)
    parser.add_argument("--timeout", type=float, default=30.0, help="seconds per step")
    parser.add_argument("--chromium", default="chromium", help="browser command")
    args = parser.parse_args()
    try:
        failures = check_page(args.page, args.screenshot, args.min_images, args.min_videos,
                              args.timeout, args.chromium)
    except PageCheckError as e:
        print(f"check_page: {e}", file=sys.stderr)
        return 2
    for failure in failures:
        print(f"{args.page}: {failure}", file=sys.stderr)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
