"""``lingua serve`` as a real process (issue 10): it refuses what would block it, keeps ticking,
and SIGTERM stops it promptly, even while the robot is busy."""

from __future__ import annotations

import os
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

import httpx
import pytest


def free_port() -> int:
    with socket.socket() as sock:
        sock.bind(("127.0.0.1", 0))
        return int(sock.getsockname()[1])


@pytest.mark.skipif(not hasattr(signal, "SIGTERM"), reason="needs POSIX signals")
def test_serve_refuses_unbounded_work_and_stops_on_sigterm(methods_dir: Path) -> None:
    port = free_port()
    command = ["serve", "--port", str(port), "--methods", str(methods_dir)]
    serve = subprocess.Popen(
        [sys.executable, "-m", "lingua_bt.interfaces.cli", *command],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    url = f"http://127.0.0.1:{port}"
    try:
        deadline = time.monotonic() + 60
        while True:
            try:
                if httpx.get(f"{url}/api/health", timeout=2).json()["ticks"] > 0:
                    break
            except httpx.HTTPError:
                pass
            assert serve.poll() is None and time.monotonic() < deadline, serve.stderr
            time.sleep(0.2)
        advance = httpx.post(f"{url}/api/directive", json={"text": "@advance 1e9s"}, timeout=5)
        assert advance.status_code == 400 and "too long" in advance.json()["error"]["message"]
        httpx.post(f"{url}/api/directive", json={"text": "@spawn block color=red on=table"})
        assert (
            httpx.post(f"{url}/api/say", json={"text": "put the red block in the bin"}).status_code
            == 202
        )
        before = httpx.get(f"{url}/api/health").json()["ticks"]
        time.sleep(0.5)
        assert httpx.get(f"{url}/api/health").json()["ticks"] > before  # still ticking
        os.kill(serve.pid, signal.SIGTERM)
        # uvicorn shuts down gracefully, then re-raises the signal so the parent sees it
        assert serve.wait(timeout=15) in (0, -signal.SIGTERM)
        _, err = serve.communicate(timeout=5)
        assert "Traceback" not in err
    finally:
        if serve.poll() is None:
            serve.kill()
            serve.wait(timeout=10)
