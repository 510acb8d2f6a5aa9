#!/usr/bin/python3
"""The manual as a site, as a reader's browser sees it.

Builds docs/ with scripts/docs (mkdocs --strict: a broken link or any warning
fails), then checks that every page of docs/ is in mkdocs.yml's navigation and
every navigation entry is a page; that no built page or stylesheet fetches
anything from outside the site (a script, style, font or picture by URL); that
every link between pages lands on a page and, with a #fragment, on a heading
of it (mkdocs 1.4 does not check fragments). Then headless Chromium (Debian
`chromium`, driven over --remote-debugging-pipe), with the site served on
127.0.0.1, opens the front page and a command page: no console error or
uncaught exception, every picture loads, no request leaves 127.0.0.1, a
screenshot that is not blank; and the search box, given a word, lists the
page that holds it.
Usage: site_check.py SOURCE_DIR SCRATCH_DIR"""
import base64
import functools
import http.server
import json
import os
import pathlib
import re
import select
import shutil
import subprocess
import threading
import time
import urllib.parse

import yaml
from PIL import Image

from checks import fail, main_with_arguments


def build(source, site):
    r = subprocess.run([str(source / "scripts/docs"), str(site)], cwd=source, capture_output=True, text=True)
    output = (r.stdout + r.stderr).strip()
    if r.returncode != 0 or "WARNING" in output:
        fail("scripts/docs (mkdocs build --strict) failed or warned:\n" + output)
    print("ok mkdocs build --strict: no warning")


def nav_pages(entries):
    for e in entries:
        value = next(iter(e.values())) if isinstance(e, dict) else e
        if isinstance(value, list):
            yield from nav_pages(value)
        else:
            yield value


def check_nav(source):
    config = yaml.safe_load((source / "mkdocs.yml").read_text())
    listed = list(nav_pages(config["nav"]))
    pages = sorted(p.name for p in (source / "docs").glob("*.md"))
    missing = sorted(set(pages) - set(listed))
    unknown = sorted(set(listed) - set(pages))
    if missing:
        fail("pages of docs/ outside the navigation of mkdocs.yml: " + ", ".join(missing))
    if unknown:
        fail("mkdocs.yml's navigation names pages that docs/ lacks: " + ", ".join(unknown))
    if len(listed) != len(set(listed)):
        fail("mkdocs.yml's navigation lists a page twice")
    print("ok navigation: %d pages, every page of docs/ in it" % len(listed))
    return listed


# A fetch from outside: a script, stylesheet, picture or frame by absolute or
# protocol-relative URL, or a CSS url()/@import of one. Links (<a href>) are not fetches.
FETCH = [re.compile(r"<(script|img|iframe|source|audio|video)\b[^>]*\bsrc=\"(https?:)?//", re.I),
         re.compile(r"<link\b[^>]*\bhref=\"(https?:)?//", re.I)]
CSS_FETCH = re.compile(r"(url\(\s*['\"]?(https?:)?//|@import\s+['\"](https?:)?//)", re.I)


def check_offline(site):
    pages = sorted(site.rglob("*.html"))
    for f in pages:
        text = f.read_text(encoding="utf-8")
        for pattern in FETCH:
            m = pattern.search(text)
            if m:
                fail("%s fetches from outside the site: %s" % (f.relative_to(site), text[m.start():m.start() + 120]))
    for f in sorted(site.rglob("*.css")):
        m = CSS_FETCH.search(f.read_text(encoding="utf-8"))
        if m:
            fail("%s fetches from outside the site: %s" % (f.relative_to(site), m.group(0)))
    print("ok offline: %d pages, no script, style, font or picture from outside" % len(pages))


def check_links(site):
    ids, links = {}, 0
    for f in site.rglob("*.html"):
        ids[f.resolve()] = set(re.findall(r'\bid="([^"]+)"', f.read_text(encoding="utf-8")))
    for f in sorted(site.rglob("*.html")):
        text = f.read_text(encoding="utf-8")
        article = text[text.find("<article"):text.find("</article>")]
        for href in re.findall(r'\bhref="([^"]+)"', article):
            if re.match(r"[a-z]+:", href):
                continue  # an outside link a reader may follow; nothing is fetched
            links += 1
            path, _, fragment = href.partition("#")
            target = (f.parent / urllib.parse.unquote(path)).resolve() if path else f.resolve()
            if target.is_dir():
                target = target / "index.html"
            if not target.exists():
                fail("%s links to %s, which the site lacks" % (f.relative_to(site), href))
            if fragment and target.suffix == ".html" and urllib.parse.unquote(fragment) not in ids[target]:
                fail("%s links to %s: no such heading there" % (f.relative_to(site), href))
    print("ok links: %d links between pages, every one lands on a page and heading" % links)


class Browser:
    """Headless Chromium over --remote-debugging-pipe (fd 3 in, fd 4 out; messages end with NUL)."""

    def __init__(self, scratch):
        to_chrome, self.write = os.pipe()
        self.read, from_chrome = os.pipe()

        def fds():
            a, b = os.dup(to_chrome), os.dup(from_chrome)
            os.dup2(a, 3)
            os.dup2(b, 4)

        command = ["chromium", "--headless", "--no-sandbox", "--disable-gpu", "--hide-scrollbars",
                   "--remote-debugging-pipe", "--user-data-dir=" + str(scratch / "profile"),
                   "--no-first-run", "--disable-extensions", "--disable-background-networking",
                   "--disable-component-update", "--disable-sync", "--disable-default-apps",
                   "--host-resolver-rules=MAP * ~NOTFOUND , EXCLUDE 127.0.0.1", "about:blank"]
        self.process = subprocess.Popen(command, preexec_fn=fds, close_fds=False, stdin=subprocess.DEVNULL,
                                        stdout=subprocess.DEVNULL, stderr=open(scratch / "chromium.log", "w"))
        os.close(to_chrome)
        os.close(from_chrome)
        self.buffer, self.next_id, self.events = b"", 0, []
        target = self.call("Target.createTarget", {"url": "about:blank"})["targetId"]
        self.session = self.call("Target.attachToTarget", {"targetId": target, "flatten": True})["sessionId"]
        for domain in ("Page", "Runtime", "Network", "Log"):
            self.call(domain + ".enable", {}, self.session)
        self.call("Emulation.setDeviceMetricsOverride",
                  {"width": 1280, "height": 900, "deviceScaleFactor": 1, "mobile": False}, self.session)

    def receive(self, timeout):
        end = time.time() + timeout
        while b"\0" not in self.buffer:
            left = end - time.time()
            if left <= 0 or not select.select([self.read], [], [], left)[0]:
                return None
            chunk = os.read(self.read, 1 << 20)
            if not chunk:
                fail("chromium closed its pipe; see chromium.log")
            self.buffer += chunk
        message, self.buffer = self.buffer.split(b"\0", 1)
        return json.loads(message)

    def call(self, method, params=None, session=None, timeout=60):
        self.next_id += 1
        message = {"id": self.next_id, "method": method, "params": params or {}}
        if session:
            message["sessionId"] = session
        os.write(self.write, json.dumps(message).encode() + b"\0")
        while True:
            m = self.receive(timeout)
            if m is None:
                fail("chromium did not answer %s within %d s" % (method, timeout))
            if m.get("id") == self.next_id:
                if "error" in m:
                    fail("chromium: %s: %s" % (method, m["error"]))
                return m.get("result", {})
            self.events.append(m)

    def drain(self, seconds):
        end = time.time() + seconds
        while time.time() < end:
            m = self.receive(end - time.time())
            if m is not None:
                self.events.append(m)

    def evaluate(self, expression):
        r = self.call("Runtime.evaluate", {"expression": expression, "returnByValue": True, "awaitPromise": True},
                      self.session)
        if "exceptionDetails" in r:
            fail("page script failed: %s" % r["exceptionDetails"])
        return r["result"].get("value")

    def open(self, url):
        self.events = []
        self.call("Page.navigate", {"url": url}, self.session)
        end = time.time() + 30
        while not any(e.get("method") == "Page.loadEventFired" for e in self.events):
            if time.time() > end:
                fail("%s did not finish loading in 30 s" % url)
            m = self.receive(1)
            if m is not None:
                self.events.append(m)
        self.drain(0.5)  # the search worker, late pictures

    def screenshot(self, path):
        data = self.call("Page.captureScreenshot", {"format": "png", "captureBeyondViewport": False}, self.session)
        path.write_bytes(base64.b64decode(data["data"]))

    def close(self):
        try:
            self.call("Browser.close", timeout=10)
        except SystemExit:
            pass
        try:
            self.process.wait(10)
        except subprocess.TimeoutExpired:
            self.process.kill()


def problems(events, origin):
    found = []
    for e in events:
        method, p = e.get("method"), e.get("params", {})
        if method == "Runtime.consoleAPICalled" and p.get("type") in ("error", "assert"):
            found.append("console error: " + " ".join(str(a.get("value", a.get("description", ""))) for a in p["args"]))
        elif method == "Runtime.exceptionThrown":
            found.append("uncaught exception: " + json.dumps(p.get("exceptionDetails", {}))[:300])
        elif method == "Log.entryAdded" and p.get("entry", {}).get("level") == "error":
            found.append("browser error: %s %s" % (p["entry"].get("text"), p["entry"].get("url", "")))
        elif method == "Network.requestWillBeSent":
            url = p["request"]["url"]
            if not (url.startswith(origin) or url.startswith("data:") or url.startswith("blob:")):
                found.append("a request leaves the site: " + url)
        elif method == "Network.loadingFailed" and not p.get("canceled"):
            found.append("a load failed: %s (%s)" % (p.get("errorText"), p.get("requestId")))
    return found


def look(browser, url, name, scratch, origin, pictures):
    browser.open(url)
    trouble = problems(browser.events, origin)
    if trouble:
        fail("%s: %s" % (name, "; ".join(trouble)))
    images = browser.evaluate("Array.from(document.querySelectorAll('article img'))"
                              ".map(i => [i.getAttribute('src'), i.complete && i.naturalWidth > 0])")
    if len(images) < pictures:
        fail("%s shows %d pictures, expected at least %d" % (name, len(images), pictures))
    broken = [src for src, ok in images if not ok]
    if broken:
        fail("%s: pictures that do not load: %s" % (name, ", ".join(broken)))
    png = scratch / (name + ".png")
    browser.screenshot(png)
    image = Image.open(png).convert("L")
    dark = sum(image.histogram()[:160]) / float(image.size[0] * image.size[1])
    if dark < 0.01:
        fail("%s: the screenshot is blank (%.4f of it dark)" % (name, dark))
    print("ok %s: loads with no console error, %d picture(s) loaded, nothing fetched from outside; "
          "screenshot %s" % (name, len(images), png))


def search(browser, word, page):
    browser.evaluate("(() => { const i = document.querySelector('input.md-search__input'); i.focus();"
                     " i.value = %s; i.dispatchEvent(new Event('input', {bubbles: true}));"
                     " i.dispatchEvent(new KeyboardEvent('keyup', {bubbles: true, key: 'y'})); })()" % json.dumps(word))
    end, links = time.time() + 15, []
    while time.time() < end:
        browser.drain(0.3)
        links = browser.evaluate("Array.from(document.querySelectorAll('.md-search-result__item a'))"
                                 ".map(a => a.getAttribute('href'))") or []
        if any(page in l for l in links):
            print("ok search: '%s' lists %d result(s), %s among them" % (word, len(links), page))
            return
    meta = browser.evaluate("(document.querySelector('.md-search-result__meta') || {}).textContent")
    fail("the search box, given '%s', does not list %s (results: %s; it says %r)" % (word, page, links, meta))


def main(source, scratch):
    source, scratch = pathlib.Path(source), pathlib.Path(scratch)
    if shutil.which("chromium") is None or shutil.which("mkdocs") is None:
        fail("chromium or mkdocs not found; scripts/setup --tests installs them")
    shutil.rmtree(scratch, ignore_errors=True)
    scratch.mkdir(parents=True)
    site = scratch / "site"
    build(source, site)
    check_nav(source)
    check_offline(site)
    check_links(site)
    class Quiet(http.server.SimpleHTTPRequestHandler):
        def log_message(self, *args):
            pass

    handler = functools.partial(Quiet, directory=str(site))
    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    threading.Thread(target=server.serve_forever, daemon=True).start()
    origin = "http://127.0.0.1:%d/" % server.server_address[1]
    browser = Browser(scratch)
    try:
        look(browser, origin, "front_page", scratch, origin, 1)
        search(browser, "reliability", "reliability")
        look(browser, origin + "scan/", "scan_page", scratch, origin, 1)
    finally:
        browser.close()
        server.shutdown()
    return 0


if __name__ == "__main__":
    main_with_arguments(main, __doc__, 2)
