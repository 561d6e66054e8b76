#!/usr/bin/env python3
"""Latency of `quatray serve` as a user sees it, in headless Chromium: from the input event
of a parameter slider to the picture decoded in the page, the first pass (640x360 for the
lecture scenes' 960x540, 1 spp) and then the full picture (the scene's size and samples),
and the server's side of each (request sent to last byte received, from the browser's
Resource Timing, and the server's own Server-Timing: scene, render, png).

For each scene: serve it, open the page, then move its first parameter slider CHANGES
times (a sweep over the slider's range, as a drag would), each change waiting for its
first pass; every FULL_EVERY-th change also waits for the full picture (the others let the
next change supersede the full render in progress, as a drag does). Prints one Markdown
table row per scene: medians and 95th percentiles in milliseconds.

    bench/serve_browser_latency.py [--quatray Q] [--changes 100] [--full-every 1] [SCENE...]

Default scenes: scenes/lectures/*.yaml. Needs chromium and chromedriver (Debian's
chromium, chromium-driver). The figures depend on the machine's load: print `uptime` beside
them."""

import argparse
import glob
import math
import os
import signal
import statistics
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "tests", "browser"))
import explorer_test as wd  # noqa: E402  (the WebDriver client of the browser test)

# One change: dispatches the input event, collects the page's "picture" events (sent once
# a picture is decoded) until the first pass, or the full picture when asked, then reads
# each picture's resource timing.
CHANGE = """
const [selector, value, waitFull, timeoutMs] = arguments;
const done = arguments[arguments.length - 1];
const img = document.getElementById("picture");
const input = document.querySelector(selector);
const pictures = [];
let finished = false;
function finish(timedOut, error) {
  if (finished) return;
  finished = true;
  img.removeEventListener("picture", on);
  img.removeEventListener("picture-error", failed);
  done({timedOut, error: error || null, pictures: pictures.map((p) => {
    const entries = performance.getEntriesByName(p.url);
    const e = entries[entries.length - 1];
    return {pass: p.pass, at: p.at - start,
            server: e ? e.responseEnd - e.requestStart : null,
            timing: e ? Object.fromEntries(e.serverTiming.map((s) => [s.name, s.duration])) : {}};
  })});
}
function on(event) {
  pictures.push(event.detail);
  if (event.detail.pass === "full" || !waitFull) finish(false);
}
function failed(event) { finish(false, event.detail.status); }
img.addEventListener("picture", on);
img.addEventListener("picture-error", failed);
setTimeout(() => finish(true), timeoutMs);
const start = performance.now();
input.value = value;
input.dispatchEvent(new Event("input"));
"""

READY = """
const i = document.getElementById("picture");
return i.complete && i.dataset.pass === "full" && document.querySelector("#params input[type=range]")
  ? true : null;
"""


def percentile(values, p):
    ordered = sorted(values)
    return ordered[max(0, math.ceil(p / 100 * len(ordered)) - 1)]


def figures(values):
    if not values:
        return "n/a"
    return f"{statistics.median(values):.0f} / {percentile(values, 95):.0f}"


def sweep(slider, changes):
    """CHANGES values across the slider's range and back, on its steps, none repeating the
    one before."""
    low, high = float(slider["min"]), float(slider["max"])
    step = float(slider["step"]) if slider["step"] not in ("", "any") else (high - low) / 100
    stops = max(1, int(round((high - low) / step)))
    values, k, direction = [], int(round((float(slider["value"]) - low) / step)), 1
    stride = max(1, stops // 50)
    for _ in range(changes):
        if not 0 <= k + direction * stride <= stops:
            direction = -direction
        k = min(stops, max(0, k + direction * stride))
        values.append(f"{low + k * step:.10g}")
    return values


def measure(browser, quatray, scene, changes, full_every):
    serve = subprocess.Popen([quatray, "serve", scene, "--port", "0"], cwd=ROOT,
                             stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
    try:
        url = serve.stdout.readline().strip()
        browser.go(url)
        wd.until("the page's first full picture", lambda: browser.js(READY), timeout=120)
        browser.js("performance.setResourceTimingBufferSize(100000);")
        slider = browser.js("const s = document.querySelector('#params input[type=range]');"
                            "return {min: s.min, max: s.max, step: s.step, value: s.value,"
                            " label: s.parentElement.querySelector('label').textContent,"
                            " name: [...document.querySelectorAll('#params input')].indexOf(s)};")
        first, first_server, full, full_server, scene_ms, render_ms, timeouts = [], [], [], [], [], [], 0
        errors = []
        for i, value in enumerate(sweep(slider, changes)):
            wait_full = (i + 1) % full_every == 0
            result = browser.js_async(CHANGE, "#params input[type=range]", value, wait_full, 20000)
            timeouts += result["timedOut"]
            if result["error"]:
                errors.append(f"{slider['name']}={value}: {result['error']}")
            shown = {p["pass"]: p for p in result["pictures"]}
            if "first" in shown:
                first.append(shown["first"]["at"])
                if shown["first"]["server"] is not None:
                    first_server.append(shown["first"]["server"])
                scene_ms.append(shown["first"]["timing"].get("scene", 0))
                render_ms.append(shown["first"]["timing"].get("render", 0))
            if wait_full and "full" in shown and "first" in shown:
                full.append(shown["full"]["at"] - shown["first"]["at"])
                if shown["full"]["server"] is not None:
                    full_server.append(shown["full"]["server"])
        return {"first": first, "first_server": first_server, "full": full,
                "full_server": full_server, "scene": scene_ms, "render": render_ms,
                "timeouts": timeouts, "errors": errors, "slider": slider["label"]}
    finally:
        serve.send_signal(signal.SIGTERM)
        try:
            serve.wait(timeout=20)
        except subprocess.TimeoutExpired:
            serve.kill()


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--quatray", default=os.path.join(ROOT, "build/release/src/quatray"))
    parser.add_argument("--changes", type=int, default=100)
    parser.add_argument("--full-every", type=int, default=1)
    parser.add_argument("scenes", nargs="*")
    args = parser.parse_args()
    scenes = args.scenes or sorted(os.path.relpath(p, ROOT) for p in
                                   glob.glob(os.path.join(ROOT, "scenes/lectures/*.yaml")))
    chromium = wd.which("chromium", "chromium-browser", "google-chrome")
    driver = wd.which("chromedriver")
    if not chromium or not driver:
        print("serve_browser_latency: needs chromium and chromedriver", file=sys.stderr)
        return 2
    port = wd.free_port()
    chromedriver = subprocess.Popen([driver, f"--port={port}"], stdout=subprocess.DEVNULL,
                                    stderr=subprocess.DEVNULL)
    browser = None
    try:
        driver_url = f"http://127.0.0.1:{port}"
        wd.until("chromedriver", lambda: wd._ready(driver_url))
        browser = wd.Browser(driver_url, chromium)
        # A change that shows no picture (an error) gives up after 20 s, well within this.
        wd.http("POST", browser.session + "/timeouts", {"script": 120000})
        print("load before:", subprocess.run(["uptime"], capture_output=True, text=True).stdout.strip())
        print(f"{args.changes} changes per scene, the full picture awaited every {args.full_every}; "
              "milliseconds, median / p95")
        print("| scene (slider) | first pass, browser | first pass, server | of it: scene; render "
              "| full after first, browser | full, server | errors; timeouts |")
        print("|---|---|---|---|---|---|---|")
        for scene in scenes:
            r = measure(browser, args.quatray, scene, args.changes, args.full_every)
            print(f"| {os.path.basename(scene)} ({r['slider']}) | {figures(r['first'])} "
                  f"| {figures(r['first_server'])} | {figures(r['scene'])}; {figures(r['render'])} "
                  f"| {figures(r['full'])} | {figures(r['full_server'])} "
                  f"| {len(r['errors'])}; {r['timeouts']} |", flush=True)
            for error in sorted(set(r["errors"])):
                print("  answered", error, "(no picture)", file=sys.stderr)
        print("load after:", subprocess.run(["uptime"], capture_output=True, text=True).stdout.strip())
        return 0
    finally:
        if browser:
            try:
                browser.close()
            except Exception:
                pass
        chromedriver.terminate()
        chromedriver.wait(timeout=20)


if __name__ == "__main__":
    sys.exit(main())
