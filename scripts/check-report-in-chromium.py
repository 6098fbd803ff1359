#!/usr/bin/env python3
"""Opens a study report's index.html in headless Chromium and checks that it works as a reader would see it.

Checks, each reported on failure:
  * the page ran with no console message and no uncaught error (report.js logs nothing when all is well);
  * report.js finished and recorded every chart as drawn (the #report-status element and body data-*);
  * every chart's rectangle in a screenshot of the whole page has drawn (non-background) pixels;
  * every relative href/src in the DOM names a file that exists, and no script, image or style loads from the
    network.
Usage: check-report-in-chromium.py REPORT_DIR [--screenshot OUT.png] [--chromium PATH] [--width PX]
Exit status: 0 when every check passes, 1 with the list of failures, 2 for bad usage (no index.html, no
Chromium).
"""
import argparse
import html.parser
import json
import os
import pathlib
import shutil
import signal
import struct
import subprocess
import sys
import tempfile
import urllib.parse
import zlib

TIMEOUT_SECONDS = 90  # per Chromium run; the process group is killed after it
VIRTUAL_TIME_MS = 20000  # virtual time the page gets to draw its charts before the DOM or screenshot is taken
MAX_HEIGHT = 16000  # tallest screenshot taken, in CSS pixels
MIN_INK_FRACTION = 0.005  # share of a chart's pixels that must differ from the white background


def run_chromium(chromium, profile, arguments):
    """Runs Chromium headless with `arguments`; returns (stdout, stderr) or raises TimeoutError."""
    command = [chromium, "--headless", "--no-sandbox", "--disable-gpu", "--no-first-run",
               "--no-default-browser-check", "--disable-extensions", "--hide-scrollbars", "--mute-audio",
               "--force-device-scale-factor=1", "--user-data-dir=" + profile, "--enable-logging=stderr", "--v=0",
               "--virtual-time-budget=%d" % VIRTUAL_TIME_MS] + arguments
    process = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, stdin=subprocess.DEVNULL,
                               start_new_session=True)
    try:
        out, err = process.communicate(timeout=TIMEOUT_SECONDS)
    except subprocess.TimeoutExpired:
        os.killpg(process.pid, signal.SIGKILL)
        process.communicate()
        raise TimeoutError("chromium did not finish within %d s" % TIMEOUT_SECONDS)
    return out.decode("utf-8", "replace"), err.decode("utf-8", "replace")


def console_messages(stderr):
    """Console lines and uncaught errors from Chromium's log."""
    return [line.strip() for line in stderr.splitlines() if ":CONSOLE" in line or "Uncaught" in line]


class DomScan(html.parser.HTMLParser):
    """Collects the report status element's text, body data attributes, and every href/src."""

    def __init__(self):
        super().__init__(convert_charrefs=True)
        self.links = []  # (tag, attribute, value)
        self.body = {}
        self.status_text = ""
        self._in_status = False

    def handle_starttag(self, tag, attrs):
        values = dict(attrs)
        if tag == "body":
            self.body = {k: v for k, v in values.items() if k.startswith("data-")}
        if values.get("id") == "report-status":
            self._in_status = True
        for name in ("href", "src"):
            if values.get(name) is not None:
                self.links.append((tag, name, values[name]))

    def handle_endtag(self, tag):
        if self._in_status and tag == "pre":
            self._in_status = False

    def handle_data(self, data):
        if self._in_status:
            self.status_text += data


def check_links(scan, folder):
    failures = []
    for tag, attribute, value in scan.links:
        parsed = urllib.parse.urlsplit(value)
        if parsed.scheme in ("http", "https") or value.startswith("//"):
            if tag != "a":
                failures.append("<%s %s=\"%s\"> loads from the network" % (tag, attribute, value))
            continue
        if parsed.scheme or value.startswith("#") or not parsed.path:
            continue
        path = folder / urllib.parse.unquote(parsed.path)
        if not path.is_file():
            failures.append("<%s %s=\"%s\"> names no file (%s)" % (tag, attribute, value, path))
    return failures


def check_status(scan):
    """The status report.js recorded, and failures read from it."""
    failures = []
    if scan.body.get("data-report-ready") != "true":
        return None, ["report.js did not finish (no data-report-ready on <body>)"]
    try:
        status = json.loads(scan.status_text)
    except ValueError as error:
        return None, ["#report-status is not JSON: %s" % error]
    if status.get("rendered") != status.get("expected"):
        failures.append("%s of %s charts drawn" % (status.get("rendered"), status.get("expected")))
    for error in status.get("errors", []):
        failures.append("page error: " + error)
    for chart in status.get("charts", []):
        if not chart.get("ok"):
            failures.append("chart %s failed: %s" % (chart.get("id"), chart.get("error")))
    return status, failures


def read_png_rgb(path):
    """(width, height, rows of RGB byte strings) of an 8-bit PNG, with PIL when present, else with zlib."""
    try:
        from PIL import Image
        image = Image.open(path).convert("RGB")
        width, height = image.size
        data = image.tobytes()
        return width, height, [data[y * width * 3:(y + 1) * width * 3] for y in range(height)]
    except ImportError:
        pass
    blob = pathlib.Path(path).read_bytes()
    if blob[:8] != b"\x89PNG\r\n\x1a\n":
        raise ValueError("%s is not a PNG" % path)
    offset, idat, header = 8, [], None
    while offset < len(blob):
        length, kind = struct.unpack(">I4s", blob[offset:offset + 8])
        chunk = blob[offset + 8:offset + 8 + length]
        if kind == b"IHDR":
            header = struct.unpack(">IIBBBBB", chunk)
        elif kind == b"IDAT":
            idat.append(chunk)
        offset += 12 + length
    width, height, depth, color, _, _, interlace = header
    channels = {0: 1, 2: 3, 4: 2, 6: 4}.get(color)
    if depth != 8 or channels is None or interlace:
        raise ValueError("%s: only 8-bit, non-interlaced grey or RGB(A) PNGs are read without PIL" % path)
    raw = zlib.decompress(b"".join(idat))
    stride = width * channels
    rows, previous = [], bytearray(stride)
    for y in range(height):
        start = y * (stride + 1)
        kind, line = raw[start], bytearray(raw[start + 1:start + 1 + stride])
        for i in range(stride):
            left = line[i - channels] if i >= channels else 0
            up = previous[i]
            if kind == 1:
                line[i] = (line[i] + left) & 255
            elif kind == 2:
                line[i] = (line[i] + up) & 255
            elif kind == 3:
                line[i] = (line[i] + ((left + up) >> 1)) & 255
            elif kind == 4:
                corner = previous[i - channels] if i >= channels else 0
                p = left + up - corner
                pa, pb, pc = abs(p - left), abs(p - up), abs(p - corner)
                line[i] = (line[i] + (left if pa <= pb and pa <= pc else up if pb <= pc else corner)) & 255
        previous = line
        if channels == 3:
            rows.append(bytes(line))
        else:
            pixels = bytearray()
            for x in range(width):
                pixel = line[x * channels:(x + 1) * channels]
                pixels += bytes(pixel[:3]) if channels == 4 else bytes([pixel[0]] * 3)
            rows.append(bytes(pixels))
    return width, height, rows


def check_ink(png, charts):
    width, height, rows = read_png_rgb(png)
    failures = []
    for chart in charts:
        rect = chart.get("rect") or {}
        x0, y0 = max(0, rect.get("x", 0)), max(0, rect.get("y", 0))
        x1, y1 = min(width, x0 + rect.get("width", 0)), min(height, y0 + rect.get("height", 0))
        if x1 - x0 < 20 or y1 - y0 < 20:
            failures.append("chart %s has no area in the screenshot (%s)" % (chart.get("id"), rect))
            continue
        ink = total = 0
        for y in range(y0, y1):
            row = rows[y]
            for x in range(x0, x1):
                r, g, b = row[3 * x], row[3 * x + 1], row[3 * x + 2]
                total += 1
                if min(r, g, b) < 235:
                    ink += 1
        if ink < MIN_INK_FRACTION * total:
            failures.append("chart %s is blank in the screenshot (%d of %d pixels drawn)" % (chart.get("id"), ink,
                                                                                         total))
    return failures


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("report", type=pathlib.Path, help="the report folder (holding index.html)")
    parser.add_argument("--screenshot", type=pathlib.Path, help="keep the full-page screenshot here")
    parser.add_argument("--chromium", help="the browser (default: chromium on PATH)")
    parser.add_argument("--width", type=int, default=1400, help="window width in CSS pixels")
    args = parser.parse_args()

    folder = args.report.resolve()
    page = folder / "index.html"
    if not page.is_file():
        print("check-report: no index.html in %s" % folder, file=sys.stderr)
        return 2
    chromium = args.chromium or shutil.which("chromium") or shutil.which("chromium-browser")
    if not chromium:
        print("check-report: chromium is not installed (scripts/setup.sh installs it)", file=sys.stderr)
        return 2

    failures = []
    with tempfile.TemporaryDirectory(prefix="rigforge-report-check-") as scratch:
        url = page.as_uri()
        try:
            dom, log = run_chromium(chromium, os.path.join(scratch, "dom-profile"),
                                    ["--window-size=%d,1000" % args.width, "--dump-dom", url])
        except TimeoutError as error:
            print("check-report: %s" % error, file=sys.stderr)
            return 1
        failures += ["console: " + line for line in console_messages(log)]
        scan = DomScan()
        scan.feed(dom)
        if not dom.strip():
            failures.append("chromium printed no DOM")
        status, status_failures = check_status(scan)
        failures += status_failures
        failures += check_links(scan, folder)

        if status is not None:
            height = max(200, min(MAX_HEIGHT, int(status.get("page", {}).get("height", 1000))))
            png = os.path.join(scratch, "page.png")
            try:
                _, shot_log = run_chromium(chromium, os.path.join(scratch, "shot-profile"),
                                           ["--window-size=%d,%d" % (args.width, height), "--screenshot=" + png,
                                            url])
            except TimeoutError as error:
                shot_log = ""
                failures.append("screenshot: %s" % error)
            if os.path.isfile(png):
                failures += check_ink(png, status.get("charts", []))
                if args.screenshot:
                    args.screenshot.parent.mkdir(parents=True, exist_ok=True)
                    shutil.copyfile(png, args.screenshot)
            else:
                failures.append("chromium wrote no screenshot" + (": " + shot_log[-500:] if shot_log else ""))

    if failures:
        print("check-report: %s fails %d check(s):" % (page, len(failures)))
        for failure in failures:
            print("  - " + failure)
        return 1
    print("check-report: %s: %d charts drawn, %d links resolve, no console messages" % (
        page, status["rendered"], len(scan.links)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
