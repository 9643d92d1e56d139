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

from lingua_bt.interfaces.web.app import RateLimiter, allowed_hosts_for, create_app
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

TRANSCRIPT_LENGTH = "() => document.querySelectorAll('#transcript li').length"


def test_browser_teaches_and_sorts_blocks(learner: ServedRobot, dialogue, is_sorted) -> None:  # type: ignore[no-untyped-def]
    """scenarios.md section 1 typed into the page, from an empty methods directory: the robot
    learns pick_up, put_in and put_away, then sorts the blocks spawned while it watches."""
    learner.period = 1.0 / 40  # real time, fast enough to stay short, slow enough to watch
    app = create_app(
        learner,
        allowed_hosts=allowed_hosts_for("127.0.0.1"),
        limiter=RateLimiter(per_second=1000, burst=1000),  # the test types faster than a person
    )
    server = ServerThread(app)
    url = server.start()
    errors: list[str] = []
    watching = dialogue.index("whenever you see a block on the table put it away")
    try:
        with sync_api.sync_playwright() as pw:
            browser = pw.chromium.launch(executable_path=CHROMIUM, args=ARGS)
            page = browser.new_page(viewport={"width": 1600, "height": 900})
            page.on("pageerror", lambda e: errors.append(str(e)))
            page.goto(url)
            page.wait_for_selector("#conn.up")
            assert page.locator(".method.learned").count() == 0  # nothing learned yet
            box = page.locator("#say")
            for number, line in enumerate(dialogue):
                before = page.evaluate(TRANSCRIPT_LENGTH)
                box.fill(line)
                box.press("Enter")
                # the line (or the directive's note) is shown once a tick has handled it ...
                page.wait_for_function(f"n => ({TRANSCRIPT_LENGTH})() > n", arg=before)
                if number < watching:  # ... and, like a person, wait for the robot to finish
                    page.wait_for_selector("#busy:text('idle')", timeout=10_000)
            # while it sorts, the tree shows the path down to the working leaf
            page.wait_for_selector("g.node.leaf.tip.RUNNING", timeout=10_000)
            assert page.locator("g.node.onpath").count() >= 3
            assert page.locator("path.edge.onpath").count() >= 2
            ARTIFACTS.mkdir(exist_ok=True)
            page.screenshot(path=str(ARTIFACTS / "viewer-running.png"))
            deadline = time.monotonic() + 30
            while not is_sorted(httpx.get(f"{url}/api/world").json()):
                assert time.monotonic() < deadline, "the blocks were not sorted in time"
                time.sleep(0.1)
            page.wait_for_selector("#busy:text('idle')")
            # the learned methods are in the library panel, marked as learned
            for label in ("pick_up", "put_in", "put_away"):
                assert page.locator(f".method.learned[data-label='{label}']").count() == 1
            # ... each with its BT.CPP download, and the tree has one too
            link = page.locator(".method[data-label='put_away'] a.download")
            assert link.get_attribute("href") == "/api/btcpp?method=put_away"
            assert page.locator("#btcpp-tree").is_visible()
            # the world is drawn from positions: three red and three blue blocks
            assert page.locator("#world rect[data-color='red']").count() == 3
            assert page.locator("#world rect[data-color='blue']").count() == 3
            assert page.locator("#relations li", has_text="in(block_1, bin)").count() == 1
            # user text is shown as text, never run as markup
            box.fill("<img src=x onerror=alert(1)> hello")
            box.press("Enter")
            page.wait_for_function(
                "() => [...document.querySelectorAll('#transcript li')]"
                ".some(li => li.textContent.includes('<img src=x'))"
            )
            assert page.locator("#transcript img").count() == 0
            page.screenshot(path=str(ARTIFACTS / "viewer-sorted.png"))
            # the timeline steps back to before the blocks moved
            page.wait_for_timeout(300)  # let the page see the last changes
            first = httpx.get(f"{url}/api/timeline").json()["first"]
            then = httpx.get(f"{url}/api/timeline/{first}").json()["world"]["relations"]
            later = [r for r in httpx.get(f"{url}/api/world").json()["relations"] if r not in then]
            assert later  # the oldest kept tick is before the sorting ended
            page.locator("#scrub").fill("0")
            page.wait_for_selector("body.history")
            page.wait_for_function(
                "t => document.querySelector('#tick').textContent === t", arg=str(first)
            )
            # the page shows the world as it was then: none of the facts that came true later
            for fact in later:
                words = f"{fact[0]}({', '.join(fact[1:])})"
                assert page.locator("#relations li", has_text=words).count() == 0, words

            page.locator("#live").click()
            assert "history" not in (page.locator("body").get_attribute("class") or "")
            browser.close()
    finally:
        server.stop()
    assert errors == []
