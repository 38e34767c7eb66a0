#!/usr/bin/env python3
"""The page checker must fail a page for each fault it claims to catch. One Chromium load of a
page with a console error, an uncaught exception, a missing image and an unplayable video; the
page also holds one good image, which must not be reported. (The passing path is covered by the
run report's browser test.)"""

import pathlib
import struct
import sys
import tempfile
import zlib

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import check_page  # noqa: E402


def tiny_png(width=4, height=4):
    """An RGB PNG with a gradient, written with the standard library only."""
    def chunk(kind, body):
        return (struct.pack(">I", len(body)) + kind + body +
                struct.pack(">I", zlib.crc32(kind + body) & 0xFFFFFFFF))
    rows = b"".join(b"\0" + bytes(v for x in range(width) for v in (x * 60, y * 60, 128))
                    for y in range(height))
    header = struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) + chunk(b"IDAT", zlib.compress(rows)) +
            chunk(b"IEND", b""))


def main():
    with tempfile.TemporaryDirectory() as tmp:
        folder = pathlib.Path(tmp)
        (folder / "good.png").write_bytes(tiny_png())
        (folder / "broken.mp4").write_bytes(b"not a video")
        page = folder / "faulty.html"
        page.write_text(
            "<!DOCTYPE html><html><head><meta charset='utf-8'><title>faulty</title></head>"
            "<body><h1>faulty page</h1><img src='good.png'><img src='missing.png'>"
            "<video muted preload='auto' src='broken.mp4'></video>"
            "<script>console.error('deliberate'); throw new Error('uncaught here');</script>"
            "</body></html>")
        failures = check_page.check_page(page, min_images=3, min_videos=1, timeout=20)
    expected = {
        "console.error: deliberate": False,
        "uncaught here": False,
        "image did not load: missing.png": False,
        "video cannot play: broken.mp4": False,
        "2 images on the page, expected at least 3": False,
    }
    for failure in failures:
        for needle in expected:
            if needle in failure:
                expected[needle] = True
    missed = [needle for needle, seen in expected.items() if not seen]
    wrongly = [f for f in failures if "good.png" in f]
    for needle in missed:
        print(f"check_page missed: {needle}", file=sys.stderr)
    for failure in wrongly:
        print(f"check_page wrongly reported: {failure}", file=sys.stderr)
    if missed or wrongly:
        print("failures it reported:\n  " + "\n  ".join(failures), file=sys.stderr)
        return 1
    # The screenshot decoder reads back what tiny_png wrote.
    width, height, channels, rows = check_page._png_pixels(tiny_png())
    if (width, height, channels) != (4, 4, 3) or rows[3][3:6] != bytes((60, 180, 128)):
        print("check_page's PNG decoder misread a known image", file=sys.stderr)
        return 1
    print(f"check_page caught all {len(expected)} faults")
    return 0


if __name__ == "__main__":
    sys.exit(main())
