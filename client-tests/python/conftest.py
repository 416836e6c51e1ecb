"""The embedded server for the client tests: the shipped kb-server.jar on a loopback ephemeral port, over
an empty data folder and no ontologies (the tests load their own data), stopped after the session."""
import os
import re
import shutil
import subprocess
import tempfile
import threading
import urllib.request
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
JAR = ROOT / "kb-plugin" / "target" / "kb-server.jar"


@pytest.fixture(scope="session")
def repo():
    """The repository URL, e.g. http://127.0.0.1:41234/repositories/kb"""
    if not JAR.is_file():
        pytest.fail(f"{JAR} is missing: build it first (mvn -B -DskipTests package; npm test does)")
    tmp = Path(tempfile.mkdtemp(prefix="kb-client-tests-"))
    (tmp / "ontologies").mkdir()
    (tmp / "no-gui").mkdir()
    env = dict(os.environ, PORT="0", HOST="127.0.0.1", DATA_DIR=str(tmp / "data"),
               ONTOLOGIES_DIR=str(tmp / "ontologies"), WARM_UP="off", STEP_IMPORT="off",
               STATIC_DIR=str(tmp / "no-gui"))
    server = subprocess.Popen(["java", "-jar", str(JAR)], cwd=ROOT, env=env, stdout=subprocess.PIPE,
                              stderr=subprocess.STDOUT, text=True)
    url = None
    lines = []
    for line in server.stdout:
        lines.append(line)
        m = re.search(r"Knowledge base ready at (http://\S+?)/? ", line)
        if m:
            url = m.group(1).rstrip("/") + "/repositories/kb"
            break
    if url is None:
        server.kill()
        pytest.fail("the server did not start:\n" + "".join(lines))
    # keep reading its output so that it never blocks on a full pipe
    threading.Thread(target=lambda: [None for _ in server.stdout], daemon=True).start()
    try:
        yield url
    finally:
        server.terminate()
        try:
            server.wait(timeout=20)
        except subprocess.TimeoutExpired:
            server.kill()
        shutil.rmtree(tmp, ignore_errors=True)


def http(method, url, body=None, headers=None):
    """(status, headers, body bytes) of one request; HTTP errors are answers too."""
    data = body.encode("utf-8") if isinstance(body, str) else body
    req = urllib.request.Request(url, data=data, method=method, headers=headers or {})
    try:
        with urllib.request.urlopen(req, timeout=60) as r:
            return r.status, r.headers, r.read()
    except urllib.error.HTTPError as e:
        return e.code, e.headers, e.read()
