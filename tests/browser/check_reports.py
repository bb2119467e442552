#!/usr/bin/env python3
"""Opens every HTML report in a real headless browser (Debian's chromium) and checks its layout.

    check_reports.py --out DIR REPORT.html [REPORT.html ...]

For each report, in chromium's own layout engine (the DevTools protocol over
--remote-debugging-pipe, python3 standard library only):

  * the page loads, has a title and an <h1>, and logs no console error, uncaught exception or
    failed resource;
  * every <text> of every inline <svg> lies inside that SVG's viewport, and inside the clip
    rectangle of any clip-path around it (clipped text is lost text);
  * no HTML element that hides its overflow (overflow hidden or clip) has more content than room;
  * no two <text> elements of one SVG overlap: their boxes (getBoundingClientRect, the glyph
    cells at the font's ascent and descent) may touch or share up to OVERLAP_TOLERANCE_PX in
    either direction; a larger intersection in both directions is an overlap (the tolerance
    is a margin for sub-pixel font rounding: no two texts of today's reports intersect at all);
  * every SVG draws data: at least one polyline, path, polygon, line, circle, ellipse or rect (the
    white background excepted) with non-empty geometry inside the plot's clip rectangle when the
    SVG has one, anywhere in the SVG otherwise;
  * with print media at A4 print width (210 mm less the page's 12 mm margins = 186 mm = 703 CSS
    px), no table and no figure is wider than the page and the page does not scroll sideways.

A screenshot of the whole page at 1280 px width is written to DIR/<report name>.png for a person
to look at; the path is printed. Failures name the report, the SVG (its title) and the text.
Chromium flakiness: each report gets a hard timeout per protocol call, a browser that dies or
stalls is restarted with a fresh --user-data-dir and the report retried once.
Exit code: 0 all good, 1 a check failed, 2 no chromium or it cannot start.
"""

import argparse
import base64
import fcntl
import json
import os
import pathlib
import select
import shutil
import subprocess
import sys
import tempfile
import time

OVERLAP_TOLERANCE_PX = 1.5  # glyph cells of adjacent lines and ticks touch; more is an overlap
INSIDE_TOLERANCE_PX = 0.5  # sub-pixel rounding of the boxes
SCREEN_WIDTH_PX = 1280
PRINT_WIDTH_PX = 703  # A4: (210 - 2 * 12) mm at 96 px per inch (html_page.cpp @page margins)
CALL_TIMEOUT_S = 20.0
MAX_SCREENSHOT_HEIGHT_PX = 16000

# Runs in the page after it has loaded. Returns a list of problems (strings), nothing when good.
CHECK_JS = r"""
(() => {
  const tolerance = %(overlap)g, inside = %(inside)g;
  const problems = [];
  const shown = (t) => JSON.stringify(t.length > 70 ? t.slice(0, 67) + '...' : t);
  const svgs = Array.from(document.querySelectorAll('svg')).filter(
      s => !s.parentElement.closest('svg'));
  svgs.forEach((svg, n) => {
    const title = svg.querySelector('text[font-weight="bold"]');
    const fig = svg.closest('figure');
    const name = 'SVG ' + (n + 1) + ' (' + (title ? shown(title.textContent)
        : fig && fig.querySelector('figcaption')
        ? shown(fig.querySelector('figcaption').textContent)
        : 'untitled') + ')';
    const frame = svg.getBoundingClientRect();
    if (frame.width < 10 || frame.height < 10) {
      problems.push(name + ': drawn ' + frame.width.toFixed(0) + ' x ' + frame.height.toFixed(0) +
                    ' px');
      return;
    }
    // The clip rectangle of each clip-path, in page pixels.
    const clipRect = (el) => {
      const g = el.closest('[clip-path]');
      if (!g || !svg.contains(g)) return null;
      const id = (g.getAttribute('clip-path').match(/#([^)]+)\)/) || [])[1];
      const shape = id ? svg.querySelector('clipPath[id="' + id + '"] > rect') : null;
      if (!shape) return null;
      // A clip path's shapes are not rendered (no client rect): map the rectangle through the
      // clipped element's user space (clipPathUnits="userSpaceOnUse", the default).
      const m = g.getScreenCTM(), x = shape.x.baseVal.value, y = shape.y.baseVal.value;
      const p = new DOMPoint(x, y).matrixTransform(m);
      const q = new DOMPoint(x + shape.width.baseVal.value,
                             y + shape.height.baseVal.value).matrixTransform(m);
      return {left: Math.min(p.x, q.x), right: Math.max(p.x, q.x), top: Math.min(p.y, q.y),
              bottom: Math.max(p.y, q.y)};
    };
    const texts = Array.from(svg.querySelectorAll('text')).filter(t => t.textContent.trim());
    const boxes = texts.map(t => t.getBoundingClientRect());
    texts.forEach((t, i) => {
      const b = boxes[i];
      const outside = (r) => b.left < r.left - inside || b.right > r.right + inside ||
                             b.top < r.top - inside || b.bottom > r.bottom + inside;
      if (outside(frame))
        problems.push(name + ': text ' + shown(t.textContent) + ' leaves the SVG (text ' +
                      [b.left - frame.left, b.top - frame.top, b.right - frame.left,
                       b.bottom - frame.top].map(v => v.toFixed(1)) +
                      ', SVG 0,0,' + frame.width.toFixed(1) + ',' + frame.height.toFixed(1) + ')');
      const clip = clipRect(t);
      if (clip && outside(clip))
        problems.push(name + ': text ' + shown(t.textContent) + ' is cut by its clip path');
    });
    for (let i = 0; i < texts.length; ++i)
      for (let j = i + 1; j < texts.length; ++j) {
        const a = boxes[i], b = boxes[j];
        const w = Math.min(a.right, b.right) - Math.max(a.left, b.left);
        const h = Math.min(a.bottom, b.bottom) - Math.max(a.top, b.top);
        if (w > tolerance && h > tolerance)
          problems.push(name + ': text ' + shown(texts[i].textContent) + ' overlaps ' +
                        shown(texts[j].textContent) + ' by ' + w.toFixed(1) + ' x ' +
                        h.toFixed(1) + ' px');
      }
    // Data: a shape with geometry, inside the plot's clip rectangle when there is one.
    const plotArea = svg.querySelector('g[clip-path]');
    const scope = plotArea || svg;
    const area = plotArea ? clipRect(plotArea) : frame;
    const shapes = Array.from(scope.querySelectorAll(
        'polyline, path, polygon, line, circle, ellipse, rect')).filter(
        s => !s.closest('clipPath, defs, marker') &&
             !(s.tagName === 'rect' && s.getAttribute('width') === '100%%'));
    const drawn = shapes.filter(s => {
      if (s.tagName === 'polyline' || s.tagName === 'polygon')
        if (s.points.numberOfItems < (s.tagName === 'polyline' ? 2 : 3)) return false;
      const bb = s.getBBox();
      if (bb.width <= 0 && bb.height <= 0) return false;
      const r = s.getBoundingClientRect();
      return !area || (r.right >= area.left && r.left <= area.right && r.bottom >= area.top &&
                       r.top <= area.bottom);
    });
    if (drawn.length === 0)
      problems.push(name + ': an empty plot (' + shapes.length + ' shapes, none with geometry' +
                    (plotArea ? ' inside the plot frame)' : ')'));
  });
  // HTML text cut off by a box that hides its overflow (a table cell, a caption, a warning).
  document.querySelectorAll('body *:not(svg):not(svg *)').forEach(e => {
    const style = getComputedStyle(e);
    const hides = (o) => o === 'hidden' || o === 'clip';
    if ((hides(style.overflowX) && e.scrollWidth > e.clientWidth + 1) ||
        (hides(style.overflowY) && e.scrollHeight > e.clientHeight + 1))
      problems.push('HTML text cut off: <' + e.tagName.toLowerCase() + '> ' +
                    shown(e.textContent.trim()) + ' needs ' + e.scrollWidth + ' x ' +
                    e.scrollHeight + ' px, shows ' + e.clientWidth + ' x ' + e.clientHeight);
  });
  const h1 = document.querySelector('h1');
  if (!document.title.trim() || !h1 || !h1.textContent.trim())
    problems.push('the page has no title or no <h1> heading: it did not render as a report');
  return {problems: problems, svgs: svgs.length,
          texts: svgs.reduce((n, s) => n + s.querySelectorAll('text').length, 0)};
})()
""" % {"overlap": OVERLAP_TOLERANCE_PX, "inside": INSIDE_TOLERANCE_PX}

# Runs in print media at A4 print width.
PRINT_JS = r"""
(() => {
  const page = document.documentElement.clientWidth, problems = [];
  const text = (e) => JSON.stringify((e.querySelector('caption, figcaption, th') || e)
                                         .textContent.trim().slice(0, 60));
  document.querySelectorAll('table, figure, svg').forEach(e => {
    if (e.tagName === 'svg' && e.closest('figure')) return;
    const r = e.getBoundingClientRect();
    if (r.right > page + 1 || r.left < -1)
      problems.push('print: ' + e.tagName.toLowerCase() + ' ' + text(e) + ' is ' +
                    r.width.toFixed(0) + ' px wide, the A4 page ' + page + ' px');
  });
  if (document.documentElement.scrollWidth > page + 1)
    problems.push('print: the page is ' + document.documentElement.scrollWidth +
                  ' px wide, the A4 page ' + page + ' px');
  return problems;
})()
"""


class BrowserError(Exception):
    """Chromium died, stalled or answered with a protocol error."""


class Chromium:
    """One headless chromium driven by the DevTools protocol: commands on fd 3, replies on fd 4."""

    def __init__(self, binary):
        self.profile = tempfile.mkdtemp(prefix="chute-chromium-")
        to_browser_r, self.to_browser = os.pipe()
        self.from_browser, from_browser_w = os.pipe()

        def wire_fds():  # in the child: its command pipe on fd 3, its reply pipe on fd 4
            high_r = fcntl.fcntl(to_browser_r, fcntl.F_DUPFD, 10)
            high_w = fcntl.fcntl(from_browser_w, fcntl.F_DUPFD, 10)
            os.dup2(high_r, 3)
            os.dup2(high_w, 4)

        self.log = open(os.path.join(self.profile, "chromium.log"), "wb")

        # --no-sandbox: CI runs as root, where chromium's sandbox refuses to start.
        self.process = subprocess.Popen(
            [binary, "--headless=new", "--no-sandbox", "--disable-gpu", "--remote-debugging-pipe",
             "--user-data-dir=" + self.profile, "--no-first-run", "--no-default-browser-check",
             "--disable-extensions", "--disable-background-networking", "--disable-sync",
             "--disable-dev-shm-usage", "--hide-scrollbars", "--mute-audio",
             "--force-device-scale-factor=1", "about:blank"],
            stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL, stderr=self.log,
            preexec_fn=wire_fds, close_fds=False)
        os.close(to_browser_r)
        os.close(from_browser_w)
        self.buffer = b""
        self.next_id = 0
        self.events = []
        self.session = None
        try:
            target = self.call("Target.createTarget", {"url": "about:blank"},
                               session=False)["targetId"]
            self.session = self.call("Target.attachToTarget",
                                     {"targetId": target, "flatten": True},
                                     session=False)["sessionId"]
            for domain in ("Page", "Runtime", "Log"):
                self.call(domain + ".enable")
        except BrowserError:
            self.close()  # a browser that never answered is not left behind
            raise

    def _read_message(self, deadline):
        while b"\0" not in self.buffer:
            left = deadline - time.monotonic()
            if left <= 0:
                raise BrowserError("no answer from chromium within %g s" % CALL_TIMEOUT_S)
            ready, _, _ = select.select([self.from_browser], [], [], left)
            if not ready:
                continue
            chunk = os.read(self.from_browser, 1 << 20)
            if not chunk:
                raise BrowserError("chromium closed its pipe (exit %s): %s" %
                                   (self.process.poll(), self._stderr_tail()))
            self.buffer += chunk
        message, self.buffer = self.buffer.split(b"\0", 1)
        return json.loads(message)

    def _stderr_tail(self):
        if self.process.poll() is None:
            return ""
        with open(self.log.name, "rb") as f:
            return f.read().decode(errors="replace")[-2000:]

    def call(self, method, params=None, session=True):
        self.next_id += 1
        message = {"id": self.next_id, "method": method, "params": params or {}}
        if session and self.session:
            message["sessionId"] = self.session
        try:
            os.write(self.to_browser, json.dumps(message).encode() + b"\0")
        except OSError as e:
            raise BrowserError("cannot write to chromium: %s %s" % (e, self._stderr_tail()))
        deadline = time.monotonic() + CALL_TIMEOUT_S
        while True:
            reply = self._read_message(deadline)
            if reply.get("id") == self.next_id:
                if "error" in reply:
                    raise BrowserError("%s: %s" % (method, reply["error"].get("message")))
                return reply.get("result", {})
            if "method" in reply:
                self.events.append(reply)

    def wait_for_event(self, method):
        deadline = time.monotonic() + CALL_TIMEOUT_S
        while True:
            for k, e in enumerate(self.events):
                if e["method"] == method:
                    del self.events[k]
                    return e
            self.events.append(self._read_message(deadline))

    def evaluate(self, expression):
        result = self.call("Runtime.evaluate", {"expression": expression, "returnByValue": True,
                                                "awaitPromise": True})
        if "exceptionDetails" in result:
            details = json.dumps(result["exceptionDetails"])[:500]
            raise BrowserError("check script failed: %s" % details)
        return result["result"].get("value")

    def close(self):
        try:  # asked to close, not waited for: a stalled browser is killed below
            os.write(self.to_browser, b'{"id": 0, "method": "Browser.close"}\0')
        except OSError:
            pass
        try:
            self.process.wait(timeout=5)
        except subprocess.TimeoutExpired:
            self.process.kill()
            self.process.wait()
        for fd in (self.to_browser, self.from_browser):
            try:
                os.close(fd)
            except OSError:
                pass
        self.log.close()
        shutil.rmtree(self.profile, ignore_errors=True)


def console_problems(events):
    problems = []
    for e in events:
        p = e.get("params", {})
        if e["method"] == "Runtime.exceptionThrown":
            d = p.get("exceptionDetails", {})
            what = d.get("exception", {}).get("description") or d.get("text")
            problems.append("console: uncaught exception: %s" % what)
        elif e["method"] == "Runtime.consoleAPICalled" and p.get("type") in ("error", "assert"):
            args = [str(a.get("value", a.get("description"))) for a in p.get("args", [])]
            problems.append("console: %s" % " ".join(args))
        elif e["method"] == "Log.entryAdded" and p.get("entry", {}).get("level") == "error":
            entry = p["entry"]
            problems.append("console: %s %s" % (entry.get("text"), entry.get("url", "")))
    return problems


def set_viewport(browser, width, height):
    browser.call("Emulation.setDeviceMetricsOverride",
                 {"width": width, "height": height, "deviceScaleFactor": 1, "mobile": False})


def check_report(browser, report, png):
    """The problems of one report (a list of strings); writes its screenshot to `png`."""
    browser.events.clear()
    browser.call("Emulation.setEmulatedMedia", {"media": "screen"})
    set_viewport(browser, SCREEN_WIDTH_PX, 900)
    navigated = browser.call("Page.navigate", {"url": report.resolve().as_uri()})
    if navigated.get("errorText"):
        return ["chromium cannot open it: %s" % navigated["errorText"]], "not loaded"
    browser.wait_for_event("Page.loadEventFired")
    browser.evaluate("document.fonts.ready.then(() => true)")
    measured = browser.evaluate(CHECK_JS)
    problems = measured["problems"]
    # The whole page in one picture: the viewport as tall as the content.
    metrics = browser.call("Page.getLayoutMetrics")
    height = int(min(MAX_SCREENSHOT_HEIGHT_PX, max(900, metrics["cssContentSize"]["height"])))
    set_viewport(browser, SCREEN_WIDTH_PX, height)
    # optimizeForSpeed: a faster PNG encoder (larger files); a tall page takes seconds otherwise.
    shot = browser.call("Page.captureScreenshot", {"format": "png", "optimizeForSpeed": True})
    png.write_bytes(base64.b64decode(shot["data"]))
    browser.call("Emulation.setEmulatedMedia", {"media": "print"})
    set_viewport(browser, PRINT_WIDTH_PX, 1000)
    problems += browser.evaluate(PRINT_JS)
    tables = browser.evaluate("document.querySelectorAll('table').length")
    problems += console_problems(browser.events)
    return problems, "%d plots, %d texts, %d tables" % (measured["svgs"], measured["texts"], tables)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", required=True, type=pathlib.Path, help="folder for screenshots")
    parser.add_argument("--chromium", default=os.environ.get("CHROMIUM", "chromium"))
    parser.add_argument("reports", nargs="+", type=pathlib.Path)
    args = parser.parse_args()
    binary = shutil.which(args.chromium)
    if not binary:
        print("FAIL: no '%s' on PATH: the browser tests need Debian's chromium (bash scripts/setup "
              "installs it)" % args.chromium)
        return 2
    missing = [str(r) for r in args.reports if not r.is_file()]
    if missing:
        print("FAIL: no such report: %s" % ", ".join(missing))
        return 1
    args.out.mkdir(parents=True, exist_ok=True)
    # One picture per report, named by its path below the reports' common folder
    # (examples/05_head_chute_design/design/design.html -> 05_head_chute_design-design-design.png).
    root = os.path.commonpath([str(r.resolve().parent) for r in args.reports])
    shot_names = {}
    for r in args.reports:
        below_root = os.path.relpath(str(r.resolve().with_suffix("")), root)
        shot_names[r] = args.out / (below_root.replace(os.sep, "-") + ".png")
    browser = None
    failed = 0
    for report in args.reports:
        started = time.monotonic()
        for attempt in (1, 2):
            try:
                if browser is None:
                    browser = Chromium(binary)
                problems, counts = check_report(browser, report, shot_names[report])
                break
            except BrowserError as e:
                print("chromium trouble on %s (attempt %d): %s" % (report, attempt, e))
                if browser is not None:
                    browser.close()
                    browser = None
                if attempt == 2:
                    print("FAIL: %s: the browser could not check it" % report)
                    return 2
        if problems:
            failed += 1
            for p in problems:
                print("FAIL: %s: %s" % (report, p))
        verdict = "bad " if problems else "ok  "
        print("%s %s (%s, %.1f s), screenshot %s" % (verdict, report, counts,
                                                     time.monotonic() - started,
                                                     shot_names[report]))
    if browser is not None:
        browser.close()
    print("%d passed, %d failed" % (len(args.reports) - failed, failed))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
