#!/usr/bin/python3
"""Test of `eigenhand view` in a real browser: headless Chromium (software WebGL)
opens the written pages from file:// with the network cut off, and the page's
self-check (#eigenhand-test) writes the test hook's counts into the DOM.

usage: /usr/bin/python3 tests/view/test_viewer_browser.py EIGENHAND SOURCE_DIR

Checks, against counts taken from the inputs themselves (not from the page):
- the fixture tests/view/fixtures/two_grasps.json: per grasp, 3 meshes (2 links
  and the object), its contacts, normals, cones and non-null forces, the cone and
  force toggles, the closing's 3 steps (no contacts before its end);
- the shipped pool pools/gripper2f-basics.yaml on designs/gripper2f: every grasp
  in pool order with its id, one contact marker per pool contact, the design's
  links with geometry;
- screenshots of both pages: the 3-D view shows many colours (shaded meshes, not
  a blank canvas) and the side panel shows the status colours.
Exit 0 when every check passes, 1 otherwise, 77 (skipped) without Chromium.
"""
import html
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from png_pixels import colours  # noqa: E402

PANEL_WIDTH = 290  # px, the side panel of tools/view/viewer.html
WINDOW = (900, 600)
STATUS_RGB = {"stable": (0x2e, 0x8b, 0x3e), "slip": (0xc2, 0x33, 0x2b), "unbalanced": (0xd0, 0x8a, 0x0e)}

failures = []


def check(ok, what):
    if not ok:
        failures.append(what)
        print("FAIL:", what)


def chromium():
    for name in ("chromium", "chromium-browser"):
        path = shutil.which(name) or ("/usr/bin/" + name if os.access("/usr/bin/" + name, os.X_OK) else None)
        if path:
            return path
    return None


def open_page(browser, page, shot, profile):
    """Starts loading page#eigenhand-test, writing a screenshot; finish() gives the self-check's JSON."""
    cmd = [browser, "--headless=new", "--no-sandbox", "--disable-gpu", "--enable-unsafe-swiftshader",
           "--use-angle=swiftshader", "--user-data-dir=" + profile, "--no-first-run", "--disable-extensions",
           "--disable-background-networking", "--disable-component-update", "--disable-sync",
           # No network: every host name fails to resolve and every proxy is a dead port.
           "--host-resolver-rules=MAP * ~NOTFOUND", "--proxy-server=127.0.0.1:9",
           "--window-size=%d,%d" % WINDOW, "--hide-scrollbars", "--virtual-time-budget=2000",
           "--screenshot=" + shot, "--dump-dom", "file://" + page + "#eigenhand-test"]
    return page, subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


def finish(started):
    """The self-check's JSON of a page started by open_page, or None (a failure) when it wrote none."""
    page, p = started
    stdout, stderr = p.communicate(timeout=120)
    m = re.search(r'<pre id="eigenhand-test">(.*?)</pre>', stdout, re.S)
    if not m or not m.group(1):
        check(False, "%s: the page wrote no self-check (exit %d); stderr tail: %s"
              % (page, p.returncode, stderr[-800:]))
        return None
    return json.loads(html.unescape(m.group(1)))


def check_screenshot(shot, statuses, what):
    if not os.path.isfile(shot):
        check(False, "%s: screenshot %s written" % (what, shot))
        return
    view, n = colours(shot, PANEL_WIDTH + 2)
    background = max(view, key=view.get)
    drawn = n - view[background]
    # Shaded triangles under two lights give many tones; a blank or failed canvas gives one or two.
    check(len(view) >= 20, "%s: the 3-D view has >= 20 distinct colours, got %d" % (what, len(view)))
    check(drawn >= 0.02 * n, "%s: >= 2%% of the 3-D view is drawn, got %.2f%%" % (what, 100.0 * drawn / n))
    panel, _ = colours(shot, 0, PANEL_WIDTH)
    for s in statuses:
        rgb = bytes(STATUS_RGB[s])
        check(panel.get(rgb, 0) >= 20, "%s: the grasp list shows the %s colour #%s" % (what, s, rgb.hex()))


def run(cmd):
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, timeout=120)
    check(p.returncode == 0, "%s: exit %d, stderr %s" % (" ".join(cmd), p.returncode, p.stderr.strip()))


def pool_expectations(pool_path):
    """(id, contact count) per grasp, read from the pool YAML with plain text matching."""
    grasps = []
    with open(pool_path) as f:
        for line in f:
            m = re.match(r"\s*- id: (\S+)", line)
            if m:
                grasps.append([m.group(1), 0])
            elif re.match(r"\s*- \{link: ", line):
                grasps[-1][1] += 1
    return grasps


def main():
    eigenhand, source = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
    browser = chromium()
    if browser is None:
        print("skipped: no chromium on this machine (Debian package chromium)")
        sys.exit(77)
    tmp = tempfile.TemporaryDirectory(prefix="viewer_browser_")
    root = tmp.name
    fixture = os.path.join(source, "tests/view/fixtures/two_grasps.json")
    pool = os.path.join(source, "pools/gripper2f-basics.yaml")
    fixture_page, pool_page = os.path.join(root, "fixture.html"), os.path.join(root, "pool.html")
    run([eigenhand, "view", "--scene", fixture, "-o", fixture_page, "--quiet"])
    run([eigenhand, "view", "--design", os.path.join(source, "designs/gripper2f"), "--pool", pool,
         "-o", pool_page, "--quiet"])
    for page in (fixture_page, pool_page):
        text = open(page, encoding="utf-8").read() if os.path.isfile(page) else ""
        check(not re.search(r"<script[^>]+src=|<link[^>]+href=|https?://\S*\.(js|css)[\"'\s)]", text),
              "%s: loads no script or style from elsewhere" % page)
        check("MIT" in text[:2000], "%s: states three.js' licence in its head comment" % page)

    # Both pages load side by side (most of a load is the browser starting and software WebGL).
    started = [open_page(browser, fixture_page, os.path.join(root, "fixture.png"), os.path.join(root, "profile-a")),
               open_page(browser, pool_page, os.path.join(root, "pool.png"), os.path.join(root, "profile-b"))]

    # --- the fixture: counts from the JSON itself ---
    with open(fixture) as f:
        scene = json.load(f)
    got = finish(started[0])
    if got:
        check(got.get("ready") is True, "fixture: the hook says ready")
        check(len(got["grasps"]) == len(scene["grasps"]) == 2, "fixture: 2 grasps listed, got %d" % len(got["grasps"]))
        for g, r in zip(scene["grasps"], got["grasps"]):
            n = len(g["contacts"])
            forces = sum(c["force"] is not None for c in g["contacts"])
            want = {"id": g["id"], "status": g["status"], "meshes": len(scene["links"]) + 1, "contacts": n,
                    "normals": n, "cones": n, "forces": forces, "trace": len(g.get("trace", [])),
                    "conesHidden": 0, "forcesHidden": 0}
            for k, v in want.items():
                check(r.get(k) == v, "fixture grasp %s: %s = %r, got %r" % (g["id"], k, v, r.get(k)))
            if g.get("trace"):
                check(r.get("contactsAtTraceStart") == 0,
                      "fixture grasp %s: no contacts at the closing's first step" % g["id"])
        check([r["forces"] for r in got["grasps"]] == [2, 2], "fixture: 2 and 2 force arrows (one force is null)")
    check_screenshot(os.path.join(root, "fixture.png"), ["stable", "slip"], "fixture")

    # --- the shipped pool: ids and contacts from the pool file, the links from the URDF ---
    want = pool_expectations(pool)
    with open(os.path.join(source, "designs/gripper2f/gripper2f.urdf")) as f:
        urdf = f.read()
    # Links drawn: those with collision geometry (the pool's objects are named shapes without meshes).
    link_meshes = sum("<collision" in block for block in re.findall(r"<link\b.*?</link>", urdf, re.S))
    check(link_meshes == 7, "test setup: 7 links with geometry in gripper2f.urdf, got %d" % link_meshes)
    check(len(want) == 15, "test setup: 15 grasps in %s, got %d" % (pool, len(want)))
    got = finish(started[1])
    if got:
        check([r["id"] for r in got["grasps"]] == [w[0] for w in want], "pool: the grasps in pool order")
        check([r["contacts"] for r in got["grasps"]] == [w[1] for w in want],
              "pool: one contact marker per pool contact: %r" % [r["contacts"] for r in got["grasps"]])
        check([r["cones"] for r in got["grasps"]] == [w[1] for w in want], "pool: one friction cone per contact")
        statuses = [r["status"] for r in got["grasps"]]
        check(statuses.count("stable") == 12 and statuses.count("slip") == 1 and statuses.count("unbalanced") == 2,
              "pool: 12 stable, 1 slip, 2 unbalanced (the pool's stated verdicts), got %r" % statuses)
        slip = [r for r in got["grasps"] if r["status"] == "slip"]
        check(slip and all(r["forces"] == 0 for r in slip), "pool: a slipping grasp has no force arrows (unsolved)")
        check(all(r["meshes"] == link_meshes for r in got["grasps"]),
              "pool: %d link meshes per grasp, got %r" % (link_meshes, [r["meshes"] for r in got["grasps"]]))
    check_screenshot(os.path.join(root, "pool.png"), ["stable"], "pool")

    print("%d failure(s)" % len(failures) if failures else "all checks passed")
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
