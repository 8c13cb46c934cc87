#!/usr/bin/env python3
"""Loads a report in headless Chromium and checks it as a reader's browser sees it.

    check_report_browser.py CHROMIUM INDEX_HTML SCREENSHOT_PNG

Drives Chromium over the DevTools protocol on --remote-debugging-pipe (file
descriptors 3 and 4, messages ending in NUL), standard library only. Fails
(exit 1, one line per problem) when
- the page logs a console error or warning, throws, or Chromium logs an
  error entry (e.g. "Failed to load resource");
- any request of the page fails (Network.loadingFailed) or answers >= 400;
- an <img> has not loaded (complete with naturalWidth 0), a <video> has an
  error or no metadata, or a link's target does not exist (a file: link's
  file on disk, a #fragment's element in the page);
- the page requests anything that is not a file: or data: URL (the report
  must work with no network).
With `--expect-problems A,B,...` it checks a page broken on purpose: exit 0
only when a problem naming each of A, B, ... is reported.
Saves a screenshot of the first screen at 1366x768 (a laptop) to
SCREENSHOT_PNG, one of the claims section beside it (NAME_claims.png), and
prints a summary of what was checked.
"""
import base64
import json
import os
import select
import subprocess
import sys
import tempfile
import time
import urllib.parse

TIMEOUT_S = 120  # the whole check; a few seconds of work, generous for a loaded CI machine


class Browser:
    def __init__(self, chromium, profile):
        r_cmd, w_cmd = os.pipe()   # we write commands -> Chromium reads fd 3
        r_evt, w_evt = os.pipe()   # Chromium writes fd 4 -> we read events
        args = [chromium, "--headless=new", "--remote-debugging-pipe", "--no-first-run",
                "--no-default-browser-check", "--disable-gpu", "--disable-extensions",
                "--disable-background-networking", "--disable-sync", "--disable-component-update",
                "--mute-audio", "--hide-scrollbars", "--disable-dev-shm-usage", f"--user-data-dir={profile}", "about:blank"]
        if os.geteuid() == 0:
            args.insert(1, "--no-sandbox")  # Chromium refuses to run as root with its sandbox

        def child_fds():
            os.dup2(r_cmd, 3)
            os.dup2(w_evt, 4)
        self.proc = subprocess.Popen(args, pass_fds=(3, 4), preexec_fn=child_fds,
                                     stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        os.close(r_cmd)
        os.close(w_evt)
        self.w, self.r = w_cmd, r_evt
        self.buf = b""
        self.next_id = 0
        self.events = []
        self.deadline = time.monotonic() + TIMEOUT_S

    def _read_message(self):
        while b"\0" not in self.buf:
            left = self.deadline - time.monotonic()
            if left <= 0:
                raise TimeoutError("Chromium did not answer in time")
            ready, _, _ = select.select([self.r], [], [], left)
            if ready:
                chunk = os.read(self.r, 1 << 20)
                if not chunk:
                    raise RuntimeError("Chromium closed the DevTools pipe (did it start?)")
                self.buf += chunk
        msg, self.buf = self.buf.split(b"\0", 1)
        return json.loads(msg)

    def send(self, method, params=None, session=None):
        self.next_id += 1
        msg = {"id": self.next_id, "method": method, "params": params or {}}
        if session:
            msg["sessionId"] = session
        os.write(self.w, json.dumps(msg).encode() + b"\0")
        while True:
            m = self._read_message()
            if m.get("id") == self.next_id:
                if "error" in m:
                    raise RuntimeError(f"{method}: {m['error']}")
                return m.get("result", {})
            self.events.append(m)

    def wait_event(self, method, session, seconds):
        end = min(self.deadline, time.monotonic() + seconds)
        seen = len(self.events)
        while time.monotonic() < end:
            for m in self.events[seen:]:
                if m.get("method") == method and m.get("sessionId") == session:
                    return m
            seen = len(self.events)
            old, self.deadline = self.deadline, end
            try:
                self.events.append(self._read_message())
            except TimeoutError:
                break
            finally:
                self.deadline = old
        return None

    def close(self):
        try:
            self.send("Browser.close")
        except (RuntimeError, OSError, TimeoutError):
            pass
        try:
            self.proc.wait(10)
        except subprocess.TimeoutExpired:
            self.proc.kill()


CHECK_JS = r"""
(async () => {
  const vids = [...document.querySelectorAll('video')];
  await Promise.all(vids.map(v => v.readyState >= 1 || v.error ? null :
      new Promise(r => { v.addEventListener('loadedmetadata', r); v.addEventListener('error', r);
                         setTimeout(r, 10000); })));
  return JSON.stringify({
    imgs: [...document.images].map(i => ({src: i.currentSrc || i.src, ok: i.complete && i.naturalWidth > 0})),
    videos: vids.map(v => ({src: v.currentSrc || v.src, ok: !v.error && v.readyState >= 1})),
    links: [...document.querySelectorAll('a[href]')].map(a => a.href),
    ids: [...document.querySelectorAll('[id]')].map(e => e.id),
    claims: document.querySelectorAll('tr.claim').length,
    title: document.title,
  });
})()
"""


def main(argv):
    expect = []
    if len(argv) == 5 and argv[3] == "--expect-problems":
        expect = argv[4].split(",")
        argv = argv[:3]
    if len(argv) != 3:
        sys.exit(__doc__)
    chromium, index, shot = argv
    index = os.path.abspath(index)
    if not os.path.isfile(index):
        sys.exit(f"check_report_browser.py: {index} does not exist")
    page_url = "file://" + urllib.parse.quote(index)
    problems = []
    with tempfile.TemporaryDirectory(prefix="fivelink-chromium-") as profile:
        b = Browser(chromium, profile)
        try:
            targets = b.send("Target.getTargets")["targetInfos"]
            page = next(t for t in targets if t["type"] == "page")
            sid = b.send("Target.attachToTarget", {"targetId": page["targetId"], "flatten": True})["sessionId"]
            for domain in ("Page", "Runtime", "Log", "Network"):
                b.send(f"{domain}.enable", session=sid)
            b.send("Emulation.setDeviceMetricsOverride",
                   {"width": 1366, "height": 768, "deviceScaleFactor": 1, "mobile": False}, session=sid)
            b.send("Page.navigate", {"url": page_url}, session=sid)
            if not b.wait_event("Page.loadEventFired", sid, 60):
                problems.append("the page did not finish loading within 60 s")
            res = b.send("Runtime.evaluate", {"expression": CHECK_JS, "awaitPromise": True,
                                              "returnByValue": True}, session=sid)
            if "exceptionDetails" in res:
                raise RuntimeError(f"check script failed: {res['exceptionDetails']}")
            dom = json.loads(res["result"]["value"])
            png = b.send("Page.captureScreenshot", {"format": "png"}, session=sid)["data"]
            with open(shot, "wb") as f:
                f.write(base64.b64decode(png))
            # A second screen: the claims tables, as a reader scrolled to them.
            b.send("Runtime.evaluate", {"expression": "document.getElementById('claims').scrollIntoView()"},
                   session=sid)
            png = b.send("Page.captureScreenshot", {"format": "png"}, session=sid)["data"]
            with open(os.path.splitext(shot)[0] + "_claims.png", "wb") as f:
                f.write(base64.b64decode(png))
        finally:
            b.close()
    requests = {}
    for m in b.events:
        meth, p = m.get("method", ""), m.get("params", {})
        if meth == "Runtime.consoleAPICalled" and p.get("type") in ("error", "warning", "assert"):
            text = " ".join(str(a.get("value", a.get("description", ""))) for a in p.get("args", []))
            problems.append(f"console {p['type']}: {text}")
        elif meth == "Runtime.exceptionThrown":
            problems.append(f"exception: {p['exceptionDetails'].get('text')}")
        elif meth == "Log.entryAdded" and p["entry"].get("level") in ("error", "warning"):
            e = p["entry"]
            problems.append(f"log {e['level']}: {e.get('text')} {e.get('url', '')}")
        elif meth == "Network.requestWillBeSent":
            url = p["request"]["url"]
            requests[p["requestId"]] = url
            if not url.startswith(("file:", "data:")):
                problems.append(f"network request to a non-local URL: {url}")
        elif meth == "Network.loadingFailed":
            problems.append(f"failed to load {requests.get(p['requestId'], '?')}: {p.get('errorText')}")
        elif meth == "Network.responseReceived" and p["response"].get("status", 200) >= 400:
            problems.append(f"HTTP {p['response']['status']} for {p['response']['url']}")
    for kind in ("imgs", "videos"):
        for e in dom[kind]:
            if not e["ok"]:
                problems.append(f"{kind[:-1]} did not load: {e['src']}")
    ids = set(dom["ids"])
    for link in dom["links"]:
        u = urllib.parse.urlparse(link)
        if u.scheme == "file":
            path = urllib.parse.unquote(u.path)
            if path == index and u.fragment:
                if u.fragment not in ids:
                    problems.append(f"link to a missing anchor #{u.fragment}")
            elif not os.path.exists(path):
                problems.append(f"link to a missing file: {path}")
        elif u.scheme not in ("data",):
            problems.append(f"link leaves the output folder: {link}")
    for p in problems:
        print(f"check_report_browser.py: {p}")
    if expect:  # a page made broken on purpose: each named problem must be reported
        missed = [e for e in expect if not any(e in p for p in problems)]
        for e in missed:
            print(f"check_report_browser.py: expected a problem with '{e}', none reported")
        return 1 if missed else 0
    print(f"checked {len(dom['imgs'])} images, {len(dom['videos'])} videos, {len(dom['links'])} links, "
          f"{len(requests)} requests, {dom['claims']} claims rows; screenshot {shot}")
    if not dom["imgs"] or not dom["claims"]:
        print("check_report_browser.py: the page has no images or no claims rows")
        return 1
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
