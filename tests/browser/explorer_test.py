#!/usr/bin/env python3
"""The explorer page in a real browser: headless Chromium driven by chromedriver over the
WebDriver protocol (Python's standard library only). Loads the page served for a copy of
explorer.yaml, moves the parameter slider and the time slider and waits for the picture
to change, checks the node panel against /explain.json, clicks the picture's middle and
checks the hub's row is selected and its rotation shown in every form, runs the "copy
command" line and compares its PNG with the page's picture byte for byte, presses the
copy button, switches the labels' language, plays and pauses, saves an edit and a broken
edit and sees the page follow, and checks the page asked no other host.
Screenshots go to OUT_DIR.

    explorer_test.py QUATRAY SCENE OUT_DIR

Exits 77 (CTest: skipped) when chromium or chromedriver is not installed."""

import base64
import json
import os
import shlex
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time
import urllib.error
import urllib.request

SKIP = 77
WAIT = 60  # seconds any one step may take on a loaded machine


def which(*names):
    for name in names:
        path = shutil.which(name)
        if path:
            return path
    return None


def http(method, url, body=None):
    data = json.dumps(body).encode() if body is not None else None
    request = urllib.request.Request(url, data=data, method=method,
                                     headers={"Content-Type": "application/json"})
    try:
        with urllib.request.urlopen(request, timeout=WAIT) as response:
            return json.loads(response.read() or b"null")
    except urllib.error.HTTPError as e:
        raise RuntimeError(f"{method} {url}: {e.code} {e.read()[:500]!r}") from None


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def until(what, check, timeout=WAIT):
    end = time.monotonic() + timeout
    while True:
        value = check()
        if value:
            return value
        if time.monotonic() > end:
            raise AssertionError("timed out waiting for " + what)
        time.sleep(0.05)


class Browser:
    def __init__(self, driver_url, chromium):
        self.base = driver_url
        options = {"binary": chromium, "args": [
            "--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
            "--window-size=1400,1000", "--no-first-run", "--disable-extensions",
            "--disable-background-networking", "--disable-component-update", "--disable-sync"]}
        answer = http("POST", driver_url + "/session", {
            "capabilities": {"alwaysMatch": {"browserName": "chrome",
                                             "goog:chromeOptions": options}}})
        self.session = driver_url + "/session/" + answer["value"]["sessionId"]

    def go(self, url):
        http("POST", self.session + "/url", {"url": url})

    def js(self, script, *args):
        return http("POST", self.session + "/execute/sync",
                    {"script": script, "args": list(args)})["value"]

    def js_async(self, script, *args):
        return http("POST", self.session + "/execute/async",
                    {"script": script, "args": list(args)})["value"]

    def click(self, css):
        element = http("POST", self.session + "/element", {"using": "css selector", "value": css})
        element_id = next(iter(element["value"].values()))
        http("POST", self.session + f"/element/{element_id}/click", {})

    def screenshot(self, path):
        png = http("GET", self.session + "/screenshot")["value"]
        with open(path, "wb") as f:
            f.write(base64.b64decode(png))

    def close(self):
        http("DELETE", self.session)


PICTURE_BYTES = """
const done = arguments[arguments.length - 1];
fetch(document.getElementById("picture").src).then((r) => r.arrayBuffer()).then((b) => {
  const bytes = new Uint8Array(b);
  let text = "";
  for (let i = 0; i < bytes.length; i += 8192)
    text += String.fromCharCode.apply(null, bytes.subarray(i, i + 8192));
  done(btoa(text));
});
"""

SET_INPUT = """
const input = document.querySelector(arguments[0]);
input.value = arguments[1];
input.dispatchEvent(new Event("input"));
"""


def full_picture(browser, width, old_src):
    """Waits for the full picture (not the first pass) that replaced old_src; returns
    (src, bytes)."""
    src = until("the full picture", lambda: browser.js(
        "const i = document.getElementById('picture');"
        "return i.complete && i.dataset.pass === 'full' && i.naturalWidth === arguments[0]"
        " && i.src !== arguments[1] ? i.src : null;", width, old_src or ""))
    return src, base64.b64decode(browser.js_async(PICTURE_BYTES))


def fixed(values, digits=4):
    return "[" + ", ".join(f"{v:.{digits}f}" for v in values) + "]"


def main():
    chromium = which("chromium", "chromium-browser", "google-chrome")
    driver = which("chromedriver")
    if not chromium or not driver:
        print("explorer_test: skipped: needs chromium and chromedriver "
              "(apt-get install chromium chromium-driver)")
        return SKIP
    quatray, scene_source, out_dir = sys.argv[1:4]
    os.makedirs(out_dir, exist_ok=True)
    work = tempfile.mkdtemp(prefix="quatray-browser-")
    shutil.copy(scene_source, os.path.join(work, "scene.yaml"))
    scene = os.path.join(work, "scene.yaml")
    serve = subprocess.Popen([quatray, "serve", "scene.yaml", "--port", "0"], cwd=work,
                             stdout=subprocess.PIPE, stderr=open(os.path.join(work, "serve.err"), "w"),
                             text=True)
    driver_port = free_port()
    chromedriver = subprocess.Popen([driver, f"--port={driver_port}"], stdout=subprocess.DEVNULL,
                                    stderr=subprocess.DEVNULL)
    browser = None
    try:
        url = serve.stdout.readline().strip()
        assert url.startswith("http://127.0.0.1:"), url
        driver_url = f"http://127.0.0.1:{driver_port}"
        until("chromedriver", lambda: _ready(driver_url))
        browser = Browser(driver_url, chromium)
        info = json.load(urllib.request.urlopen(url + "api/params"))
        width = info["width"]

        browser.go(url)
        src, first = full_picture(browser, width, None)
        until("the node table", lambda: browser.js("return document.querySelectorAll('#nodes tbody tr').length") == 6)
        browser.screenshot(os.path.join(out_dir, "loaded.png"))
        print("loaded:", len(first), "bytes of picture")

        # The parameter slider, then the time slider: each changes the picture.
        browser.js(SET_INPUT, "#params input[type=range]", "70")
        src, turned = full_picture(browser, width, src)
        assert turned != first, "the picture did not change with phi"
        browser.js(SET_INPUT, "#time", "1")
        src, later = full_picture(browser, width, src)
        assert later != turned, "the picture did not change with t"

        # The node table says what explain --json says for that moment and parameter.
        explain = json.load(urllib.request.urlopen(url + "explain.json?t=1.000000&set.phi=70"))
        rows = until("the table at t = 1", lambda: browser.js(
            "const rows = [...document.querySelectorAll('#nodes tbody tr')]"
            ".map((tr) => [...tr.children].map((td) => td.textContent));"
            "return rows.length === 6 && rows[4][2] === arguments[0] ? rows : null;",
            fixed(explain["nodes"][2]["world"]["q"])))
        for k, node in enumerate(explain["nodes"]):
            world, local = rows[2 * k], rows[2 * k + 1]
            assert world[0] == node["name"] and world[1] == "world" and local[0] == "local", (world, local)
            assert world[7] == fixed(node["world"]["position"]), (world, node)
            for row, r in ((world[1:7], node["world"]), (local, node["local"])):
                assert row[2] == fixed(r["axis"]) and row[3] == f"{r['angle']:.3f}", (row, r)
                assert row[5] == "\n".join(fixed(m) for m in r["matrix"]), (row, r)
                assert row[1] == fixed(r["q"]), (row, r)

        # A click in the picture's middle lands on the hub: its row is selected and its
        # rotation shown as q, axis and angle, Euler angles and matrix.
        browser.click("#picture")
        selected = until("a selected row", lambda: browser.js(
            "const tr = document.querySelector('#nodes tbody tr.selected');"
            "return tr ? tr.dataset.name : null;"))
        assert selected == "hub", selected
        hub = explain["nodes"][0]
        panel = browser.js("return Object.fromEntries(['selected-name', 'world-q', 'local-q',"
                           " 'world-axis-angle', 'world-euler', 'world-matrix']"
                           ".map((id) => [id, document.getElementById(id).textContent]));")
        assert panel["selected-name"] == "hub", panel
        assert panel["world-q"] == fixed(hub["world"]["q"]), panel
        assert panel["local-q"] == fixed(hub["local"]["q"]), panel
        assert panel["world-axis-angle"] == (fixed(hub["world"]["axis"]) + " by " +
                                             f"{hub['world']['angle']:.3f}°"), panel
        # phi = 70 about +Z: Euler angles (about X, Y, Z) [0, 0, 70].
        euler, order = panel["world-euler"].rsplit(" ", 1)
        assert order == "(XYZ)", panel
        assert [abs(a - b) < 0.006 for a, b in zip(json.loads(euler), [0, 0, 70])] == [True] * 3, panel
        assert panel["world-matrix"] == "\n".join(fixed(r) for r in hub["world"]["matrix"]), panel
        browser.screenshot(os.path.join(out_dir, "selected.png"))

        # "copy command" reproduces the view: the same PNG, byte for byte.
        command = shlex.split(browser.js("return document.getElementById('command').textContent"))
        print("command:", " ".join(command))
        assert command[:3] == ["quatray", "render", "scene.yaml"], command
        out = os.path.join(work, "command.png")
        subprocess.run([quatray] + command[1:] + ["-o", out], cwd=work, check=True,
                       stderr=subprocess.DEVNULL)
        with open(out, "rb") as f:
            assert f.read() == later, "the command's picture differs from the page's"
        # The button puts that line on the clipboard (the browser's, stood in for here:
        # headless Chromium grants no clipboard permission).
        browser.js("window.copied = null; Object.defineProperty(navigator, 'clipboard',"
                   " {configurable: true, value: {writeText: async (t) => { window.copied = t; }}});")
        browser.click("#copy")
        copied = until("the copied command", lambda: browser.js("return window.copied"))
        assert shlex.split(copied) == command, copied

        # The language switch offers the labels' languages and redraws in the one picked.
        languages = browser.js("return [...document.querySelectorAll('#lang option')].map((o) => o.value)")
        assert languages == ["", "en", "uk"], languages
        assert "the hub turns" in browser.js("return document.getElementById('labels').textContent")
        browser.js("const s = document.getElementById('lang'); s.value = 'uk';"
                   " s.dispatchEvent(new Event('change'));")
        src, ukrainian = full_picture(browser, width, src)
        assert ukrainian != later, "the picture did not change with the language"
        until("the labels in Ukrainian", lambda: "маточина обертається" in browser.js(
            "return document.getElementById('labels').textContent"))
        assert "--lang uk" in browser.js("return document.getElementById('command').textContent")
        browser.screenshot(os.path.join(out_dir, "ukrainian.png"))

        # Play moves the time slider at the scene's fps and the picture with it; pause
        # stops both and brings the full picture of the moment it stopped at.
        browser.click("#play")
        seen = set()
        until("three moments played", lambda: seen.add(browser.js(
            "return document.getElementById('time').value")) or len(seen) >= 3)
        until("a picture while playing", lambda: browser.js(
            "const i = document.getElementById('picture');"
            "return i.src !== arguments[0] && i.dataset.pass === 'first';", src))
        browser.click("#play")
        assert browser.js("return document.getElementById('play').textContent") == "▶"
        paused = browser.js("return document.getElementById('time').value")
        time.sleep(0.5)
        assert browser.js("return document.getElementById('time').value") == paused
        src, _ = full_picture(browser, width, src)
        print("played through", sorted(seen), "paused at t =", paused)

        # A saved edit redraws; a broken one shows its messages over the last picture.
        with open(scene) as f:
            text = f.read()
        with open(scene, "w") as f:
            f.write(text.replace("scale: 1.6", "scale: 2.4"))
        src, edited = full_picture(browser, width, src)
        assert edited != later, "the picture did not follow the edit"
        with open(scene, "w") as f:
            f.write(text.replace("    scale: 1.6\n", "    scale: [1.6\n"))
        errors = until("the error messages", lambda: browser.js(
            "const e = document.getElementById('errors');"
            "return e.hidden ? null : e.textContent;"))
        assert "scene.yaml:" in errors and "error:" in errors, errors
        assert browser.js("return document.getElementById('picture').src") == src
        browser.screenshot(os.path.join(out_dir, "broken.png"))

        # Nothing from anywhere but the server.
        origin = url.rstrip("/")
        asked = browser.js("return performance.getEntriesByType('resource').map((e) => e.name)"
                           ".concat([location.href]);")
        others = [a for a in asked if not a.startswith(origin + "/")]
        assert not others, others
        print("requests:", len(asked), "all to", origin)
        check_copies(browser, quatray, os.path.join(os.path.dirname(scene_source), "copies.yaml"),
                     out_dir)
        print("explorer_test: passed; screenshots in", out_dir)
        return 0
    finally:
        if browser:
            try:
                browser.close()
            except Exception:
                pass
        chromedriver.terminate()
        serve.send_signal(signal.SIGTERM)
        try:
            status = serve.wait(timeout=20)
        except subprocess.TimeoutExpired:
            serve.kill()
            status = -1
        chromedriver.wait(timeout=20)
        if status != 0:
            print("serve ended with", status, file=sys.stderr)
        shutil.rmtree(work, ignore_errors=True)


def check_copies(browser, quatray, scene, out_dir):
    """A scene of 200 scattered copies: the panel lists 8 of them and says how many more
    there are; a click on one it does not list selects it, lists it and shows its
    rotation as /explain.json has it."""
    serve = subprocess.Popen([quatray, "serve", scene, "--port", "0"], stdout=subprocess.PIPE,
                             stderr=subprocess.DEVNULL, text=True)
    try:
        url = serve.stdout.readline().strip()
        browser.go(url)
        full_picture(browser, 320, None)
        names = lambda: browser.js("return [...document.querySelectorAll('#nodes tbody tr')]"
                                   ".map((tr) => tr.dataset.name || tr.textContent);")
        rows = until("the listed copies", lambda: names() if len(names()) == 19 else None)
        assert rows[:2] == ["dots", "dots"] and rows[2:18:2] == [f"dots[{k}]" for k in range(8)], rows
        assert rows[18].startswith("… 192 more copies of dots (200 in all)"), rows
        browser.click("#picture")
        selected = until("a selected copy", lambda: browser.js(
            "const tr = document.querySelector('#nodes tbody tr.selected');"
            "return tr ? tr.dataset.name : null;"))
        k = int(selected[len("dots["):-1])
        assert selected == f"dots[{k}]" and k >= 8, selected
        rows = names()
        assert rows[-1].startswith("… 191 more copies"), rows
        copy = next(n for n in json.load(urllib.request.urlopen(url + "explain.json"))["nodes"]
                    if n["name"] == selected)
        panel = browser.js("return ['selected-name', 'world-q', 'local-q']"
                           ".map((id) => document.getElementById(id).textContent);")
        assert panel == [selected, fixed(copy["world"]["q"]), fixed(copy["local"]["q"])], (panel, copy)
        browser.screenshot(os.path.join(out_dir, "copies.png"))
        print("copies: selected", selected, "of 200, 9 listed")
    finally:
        serve.send_signal(signal.SIGTERM)
        serve.wait(timeout=20)


def _ready(driver_url):
    try:
        return http("GET", driver_url + "/status")["value"]["ready"]
    except (OSError, RuntimeError):
        return False


if __name__ == "__main__":
    sys.exit(main())
