"""The command line and the server's worker, as processes."""
import json
import os
import subprocess
import sys

import rdflib

from step_import import samples

ROOT = os.path.join(os.path.dirname(__file__), "..")


def run_cli(*args, **kwargs):
    return subprocess.run([sys.executable, "-m", "step_import", *args], cwd=ROOT, capture_output=True, **kwargs)


def test_command_line_writes_only_turtle_to_standard_output(tmp_path):
    step = tmp_path / "plate.step"
    step.write_bytes(samples.plate())
    r = run_cli(str(step), "--name", "My plate")
    assert r.returncode == 0, r.stderr
    g = rdflib.Graph().parse(data=r.stdout.decode(), format="turtle")  # nothing but Turtle on stdout
    assert "My plate" in [str(o) for o in g.objects(None, rdflib.RDFS.label)]
    assert b"1 part(s), 11 faces" in r.stderr


def test_command_line_refuses_with_a_message_and_exit_code_1(tmp_path):
    bad = tmp_path / "notes.step"
    bad.write_text("these are not CAD data\n")
    r = run_cli(str(bad))
    assert r.returncode == 1
    assert r.stdout == b""
    assert b"not a STEP file" in r.stderr
    missing = run_cli(str(tmp_path / "missing.step"))
    assert missing.returncode == 1 and b"cannot read" in missing.stderr


def test_worker_answers_requests_one_after_the_other():
    worker = subprocess.Popen([sys.executable, "-m", "step_import.worker"], cwd=ROOT, stdin=subprocess.PIPE,
                              stdout=subprocess.PIPE, stderr=subprocess.DEVNULL)
    try:
        assert json.loads(worker.stdout.readline()) == {"ready": True}
        for data, name in ((samples.shaft(), "S"), (b"not step at all", None), (samples.block(), None)):
            worker.stdin.write(json.dumps({"length": len(data), "name": name}).encode() + b"\n" + data)
            worker.stdin.flush()
            answer = json.loads(worker.stdout.readline())
            if data.startswith(b"not"):
                assert answer == {"ok": False, "kind": "input", "error": answer["error"]}
                assert "not a STEP file" in answer["error"]
                continue
            assert answer["ok"] is True
            assert answer["mediaType"] == "text/turtle"
            body = worker.stdout.read(answer["length"]).decode()
            assert body.startswith("# Converted from a STEP file")
            assert answer["parts"][0]["faces"] == (5 if name == "S" else 12)
            if name:
                assert answer["parts"][0]["label"] == "S"
        # what the GUI asks for: RDF4J's binary RDF (kb-plugin's StepImportEndpointTest reads it with RDF4J)
        data = samples.shaft()
        worker.stdin.write(json.dumps({"length": len(data), "format": "binary"}).encode() + b"\n" + data)
        worker.stdin.flush()
        answer = json.loads(worker.stdout.readline())
        assert answer["ok"] is True and answer["mediaType"] == "application/x-binary-rdf"
        assert worker.stdout.read(answer["length"]).startswith(b"BRDF\x00\x00\x00\x02\x05UTF-8")
        worker.stdin.close()
        assert worker.wait(timeout=30) == 0  # end of input ends it
    finally:
        worker.kill()
