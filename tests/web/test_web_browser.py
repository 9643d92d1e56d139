"""The real page in a real browser: Playwright's Python package driving Debian's chromium.

Skips (with the reason) when either is missing locally; CI installs both (``apt-get install -y
chromium`` and ``pip install playwright``; never ``playwright install``, which downloads a browser).
"""

from __future__ import annotations

import os
import shutil
import time
from pathlib import Path

import httpx
import pytest

from lingua_bt.interfaces.web.app import allowed_hosts_for, create_app
from lingua_bt.interfaces.web.robot import ServedRobot

CHROMIUM = os.environ.get("LINGUA_CHROMIUM", "/usr/bin/chromium")
ARGS = [
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
]
ARTIFACTS = Path(__file__).resolve().parents[2] / "test-artifacts"

sync_api = pytest.importorskip(
    "playwright.sync_api", reason="playwright is not installed (pip install playwright)"
)
if not (Path(CHROMIUM).exists() or shutil.which(CHROMIUM)):
    pytest.skip(f"no chromium at {CHROMIUM} (apt-get install -y chromium)", allow_module_level=True)

from test_web_server import ServerThread  # noqa: E402


def test_browser_sorts_blocks(robot: ServedRobot, dialogue, is_sorted) -> None:  # type: ignore[no-untyped-def]
    robot.period = 1.0 / 20  # the real rate, so the running path is on screen long enough
    server = ServerThread(create_app(robot, allowed_hosts=allowed_hosts_for("127.0.0.1")))
    url = server.start()
    errors: list[str] = []
    try:
        with sync_api.sync_playwright() as pw:
            browser = pw.chromium.launch(executable_path=CHROMIUM, args=ARGS)
            page = browser.new_page(viewport={"width": 1600, "height": 900})
            page.on("pageerror", lambda e: errors.append(str(e)))
            page.goto(url)
            page.wait_for_selector("#conn.up")
            box = page.locator("#say")
            saw_path = False
            for line in dialogue:
                box.fill(line)
                box.press("Enter")
                page.wait_for_function(
                    "t => [...document.querySelectorAll('#transcript li')]"
                    ".some(li => li.textContent.includes(t))",
                    arg=line.split("=")[-1] if line.startswith("@") else line,
                )
                if not line.startswith("@"):
                    # while it runs, the tree shows the path to the working leaf
                    page.wait_for_selector("g.node.leaf.tip.RUNNING", timeout=5000)
                    saw_path = page.locator("g.node.onpath").count() >= 3
                    assert page.locator("path.edge.onpath").count() >= 2
                    ARTIFACTS.mkdir(exist_ok=True)
                    page.screenshot(path=str(ARTIFACTS / "viewer-running.png"))
            deadline = time.monotonic() + 30
            while not is_sorted(httpx.get(f"{url}/api/world").json()):
                assert time.monotonic() < deadline, "the blocks were not sorted in time"
                time.sleep(0.1)
            page.wait_for_selector("#busy:text('idle')")
            assert saw_path
            # methods in the library panel, world drawn from positions
            for label in ("pick_up", "put_in"):
                assert page.locator(f".method[data-label='{label}']").count() == 1
            assert page.locator("#world rect[data-color='red']").count() == 1
            assert page.locator("#relations li", has_text="in(block_1, bin)").count() == 1
            # user text is shown as text, never run as markup
            box.fill("<img src=x onerror=alert(1)> hello")
            box.press("Enter")
            page.wait_for_function(
                "() => [...document.querySelectorAll('#transcript li')]"
                ".some(li => li.textContent.includes('<img src=x'))"
            )
            assert page.locator("#transcript img").count() == 0
            # the timeline steps back to before the blocks moved
            page.screenshot(path=str(ARTIFACTS / "viewer-sorted.png"))
            page.wait_for_timeout(300)  # let the page see the last changes
            first = httpx.get(f"{url}/api/timeline").json()["first"]
            page.locator("#scrub").fill("0")
            page.wait_for_selector("body.history")
            page.wait_for_function(
                "t => document.querySelector('#tick').textContent === t", arg=str(first)
            )
            # the page shows the world as it was then: the blue block not yet in the box
            assert not is_sorted(httpx.get(f"{url}/api/timeline/{first}").json()["world"])
            assert page.locator("#relations li", has_text="in(block_2, box)").count() == 0

            page.locator("#live").click()
            assert "history" not in (page.locator("body").get_attribute("class") or "")
            browser.close()
    finally:
        server.stop()
    assert errors == []
