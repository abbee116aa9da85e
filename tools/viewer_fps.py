#!/usr/bin/python3
"""Frames per second of a flypath browser view (`flypath plot ... -o view.html`) in headless
chromium, WebGL on the CPU (SwiftShader): opens view.html#fps=SECONDS (the page plays the path
and counts its requestAnimationFrame draws over that time), prints the page's report.

  tools/viewer_fps.py view.html [--seconds 5] [--size 1280x863] [--fragment view=camera]

--size is chromium's window; the page gets it less the window chrome (143 pixels of height
here in headless mode: 1280x863 gives a 1280x720 page). The report names the page's size.

Debian's /usr/bin/python3, standard library only. Chromium stays open through its DevTools
pipe (--remote-debugging-pipe) until the page has reported, then is closed.
"""
import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("html")
    parser.add_argument("--seconds", type=float, default=5.0)
    parser.add_argument("--size", default="1280x720")
    parser.add_argument("--fragment", default="", help="more of the URL fragment, e.g. view=camera")
    parser.add_argument("--chromium", default=os.environ.get("FLYPATH_CHROMIUM") or shutil.which("chromium"))
    args = parser.parse_args()
    if not args.chromium:
        sys.exit("viewer_fps: chromium not found (apt-get install chromium, or set FLYPATH_CHROMIUM)")
    width, height = args.size.lower().split("x")
    fragment = "fps=%g" % args.seconds + ("&" + args.fragment if args.fragment else "")
    url = "file://" + os.path.abspath(args.html) + "#" + fragment

    # fd 3: commands to chromium, fd 4: its replies (the DevTools pipe).
    to_browser_r, to_browser_w = os.pipe()
    from_browser_r, from_browser_w = os.pipe()
    profile = tempfile.mkdtemp(prefix="flypath-fps-")

    # Copies above 4 first, so that neither end already sits on 3 or 4 (dup2 onto itself would
    # keep the close-on-exec flag).
    theirs = [os.dup(to_browser_r), os.dup(from_browser_w)]

    def child_fds():
        os.dup2(theirs[0], 3)
        os.dup2(theirs[1], 4)

    command = [args.chromium, "--headless", "--no-sandbox", "--disable-gpu", "--use-gl=angle",
               "--use-angle=swiftshader", "--enable-unsafe-swiftshader", "--hide-scrollbars",
               "--no-first-run", "--enable-logging=stderr", "--v=0", "--remote-debugging-pipe",
               "--user-data-dir=" + profile, "--window-size=%s,%s" % (width, height), url]
    browser = subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                               preexec_fn=child_fds, close_fds=False, text=True)
    for fd in [to_browser_r, from_browser_w] + theirs:
        os.close(fd)
    report = None
    problems = []
    deadline = time.time() + args.seconds + 60
    try:
        for line in browser.stderr:
            if "flypath-view fps:" in line:
                report = line.split("flypath-view fps:", 1)[1].split('", source')[0].strip()
                break
            if "Uncaught" in line:
                problems.append(line.strip())
            if time.time() > deadline:
                break
    finally:
        try:
            os.write(to_browser_w, json.dumps({"id": 1, "method": "Browser.close"}).encode() + b"\0")
        except OSError:
            pass
        try:
            browser.wait(timeout=15)
        except subprocess.TimeoutExpired:
            browser.kill()
        shutil.rmtree(profile, ignore_errors=True)
    for p in problems:
        print("page error:", p, file=sys.stderr)
    if report is None:
        sys.exit("viewer_fps: the page reported no frame rate")
    print("%s: %s" % (args.html, report))


if __name__ == "__main__":
    main()
