#!/usr/bin/env python3
"""`rpd report` opened in a real browser: Debian's chromium, headless.

    report_browser_test.py RPD MAKE_FIXTURE WORK_DIR

Writes a results database (make_report_fixture), runs `rpd report` on it, then
  1. parses the page strictly as XML (expat): it must be well-formed XHTML, self-contained (no
     external src/href), with every in-page link pointing at an id;
  2. loads a copy of it, with a checking script appended, in `chromium --headless --dump-dom`:
     after the load event every <img> must be complete with a natural size (a broken or
     undecodable image has none), and there must be one figure per headline metric.
"""
import os
import re
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET

XHTML = "{http://www.w3.org/1999/xhtml}"
CHECK = """<script>
window.addEventListener('load', function () {
  var r = [];
  for (var i = 0; i < document.images.length; ++i) {
    var im = document.images[i];
    r.push((im.complete && im.naturalWidth > 0 && im.naturalHeight > 0) ? 'ok' : 'broken');
  }
  document.body.setAttribute('data-rpd-images', r.join(','));
  document.body.setAttribute('data-rpd-figures', document.querySelectorAll('figure img').length);
});
</script>
"""


def fail(message):
    print("report_browser_test: " + message, file=sys.stderr)
    sys.exit(1)


def main():
    rpd, make_fixture, work = sys.argv[1:4]
    browser = shutil.which("chromium")
    if browser is None:
        fail("chromium is not installed (Debian package chromium): run scripts/install-deps")
    results = os.path.join(work, "browser_fixture")
    subprocess.run([make_fixture, results], check=True, stdout=subprocess.DEVNULL)
    page = os.path.join(work, "report.html")
    if os.path.exists(page):
        os.remove(page)
    subprocess.run([rpd, "report", results, "-o", page], check=True, stdout=subprocess.DEVNULL)

    # 1. strict XML
    try:
        root = ET.parse(page).getroot()
    except ET.ParseError as e:
        fail("%s is not well-formed XHTML: %s" % (page, e))
    if root.tag != XHTML + "html":
        fail("root element is %s, expected XHTML html" % root.tag)
    ids = [e.get("id") for e in root.iter() if e.get("id") is not None]
    if len(ids) != len(set(ids)):
        fail("duplicate ids")
    images = [e for e in root.iter(XHTML + "img")]
    for e in root.iter():
        for attr in ("src", "href"):
            value = e.get(attr)
            if value is None:
                continue
            if attr == "href" and not (value.startswith("#") and value[1:] in ids):
                fail("link %s does not point into the page" % value)
            if attr == "src" and not value.startswith("data:image/svg+xml;base64,"):
                fail("image %s is not embedded" % value[:60])
        if e.tag in (XHTML + "script", XHTML + "link", XHTML + "iframe"):
            fail("the page has a <%s>" % e.tag[len(XHTML):])
    headline = [f for f in root.iter(XHTML + "figure")]
    if len(images) != 3 or len(headline) != 3:
        fail("%d images in %d figures; expected one per headline metric (3)" %
             (len(images), len(headline)))

    # 2. the browser
    with open(page, encoding="utf-8") as f:
        text = f.read()
    checked = os.path.join(work, "report_checked.html")
    with open(checked, "w", encoding="utf-8") as f:
        f.write(text.replace("</body>", CHECK + "</body>"))
    run = subprocess.run([browser, "--headless", "--no-sandbox", "--disable-gpu",
                          "--virtual-time-budget=10000", "--dump-dom", "file://" + checked],
                         capture_output=True, text=True, timeout=120)
    dom = run.stdout
    found = re.search(r'data-rpd-images="([^"]*)"', dom)
    figures = re.search(r'data-rpd-figures="([0-9]+)"', dom)
    if run.returncode != 0 or not found or not figures:
        fail("chromium did not run the page's load handler (exit %d):\n%s" %
             (run.returncode, run.stderr[-2000:]))
    states = found.group(1).split(",")
    if len(states) != 3 or any(s != "ok" for s in states) or figures.group(1) != "3":
        fail("images after load: %s, figures %s" % (found.group(1), figures.group(1)))
    print("report_browser_test: %s: well-formed, %d figures, every image loaded in %s" %
          (page, len(states), os.path.basename(browser)))


if __name__ == "__main__":
    main()
