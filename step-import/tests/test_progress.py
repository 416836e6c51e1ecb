"""The conversion's progress: the worker's progress lines and how often they come."""
import json
import os
import subprocess
import sys

from OCP.TopAbs import TopAbs_ShapeEnum
from OCP.TopExp import TopExp
from OCP.collections import IndexedMap_TopoDS_Shape_TopTools_ShapeMapHasher as ShapeMap

from occ_reference import read_shape
from step_import import samples
from step_import.progress import STAGES, Progress

ROOT = os.path.join(os.path.dirname(__file__), "..")


def face_count(step: bytes) -> int:
    """The file's faces as OpenCascade's TopExp counts them (each face once), read with the plain reader."""
    faces = ShapeMap()
    TopExp.MapShapes_s(read_shape(step), TopAbs_ShapeEnum.TopAbs_FACE, faces)
    return faces.Size()


class Worker:
    def __init__(self):
        self.process = subprocess.Popen([sys.executable, "-m", "step_import.worker"], cwd=ROOT, stdin=subprocess.PIPE,
                                        stdout=subprocess.PIPE, stderr=subprocess.DEVNULL)
        assert json.loads(self.process.stdout.readline()) == {"ready": True}

    def convert(self, data: bytes, **request):
        """The progress states before the answer, the answer's header and its body."""
        self.process.stdin.write(json.dumps({"length": len(data), **request}).encode() + b"\n" + data)
        self.process.stdin.flush()
        states = []
        while True:
            line = json.loads(self.process.stdout.readline())
            if "progress" not in line:
                return states, line, self.process.stdout.read(line.get("length", 0))
            states.append(line["progress"])

    def close(self):
        self.process.stdin.close()
        self.process.wait(timeout=30)


def test_the_worker_reports_its_stages_with_face_counts_before_an_unchanged_answer():
    plate = samples.bench_faces(99)  # one part: a plate with 99 pockets, 5 · 99 + 6 faces, none on one surface with another
    cylinder = samples.split_cylinder()  # one part of 6 faces in the file, 3 once its halves are joined
    worker = Worker()
    try:
        for data, faces_in_file, faces_joined in ((plate, face_count(plate), 501), (cylinder, face_count(cylinder), 3)):
            states, answer, body = worker.convert(data, format="binary", progress=True)
            assert answer["ok"] is True
            assert answer["parts"][0]["faces"] == faces_joined
            assert [s["stage"] for s in states][0] == "reading"
            # every stage, in order, each from its first state on until the next begins
            order = [STAGES.index(s["stage"]) for s in states]
            assert order == sorted(order) and set(order) == {0, 1, 2, 3}, order
            assert faces_in_file == (501 if data is plate else 6)
            for stage, total in (("joining faces", faces_in_file), ("meshing", faces_joined), ("writing", faces_joined)):
                counted = [s for s in states if s["stage"] == stage]
                assert {s["total"] for s in counted} == {total}, stage
                assert {(s["part"], s["parts"]) for s in counted} == {(1, 1)}
                done = [s["done"] for s in counted]
                assert done == sorted(done) and done[0] == 0 and done[-1] == total, (stage, done)
            # the same answer as without progress (bar the time it took)
            plain_states, plain, plain_body = worker.convert(data, format="binary")
            assert plain_states == []
            assert plain_body == body
            untimed = lambda header: {k: v for k, v in header.items() if k not in ("seconds", "timings")}
            assert untimed(plain) == untimed(answer)
    finally:
        worker.close()


def test_a_file_of_several_parts_counts_the_faces_of_all_of_them():
    data = samples.assembly()  # a base (6 faces) and a pin (3) placed twice: two parts
    worker = Worker()
    try:
        states, answer, _ = worker.convert(data, progress=True)
    finally:
        worker.close()
    assert answer["ok"] is True and [p["faces"] for p in answer["parts"]] == [6, 3]
    writing = [s for s in states if s["stage"] == "writing"]
    assert writing[0] == {"stage": "writing", "part": 1, "parts": 2, "done": 0, "total": 9}
    assert writing[-1] == {"stage": "writing", "part": 2, "parts": 2, "done": 9, "total": 9}


def test_a_refused_file_ends_its_progress_with_the_refusal():
    worker = Worker()
    try:
        states, answer, _ = worker.convert(b"these are my notes, not a CAD file\n", progress=True)
    finally:
        worker.close()
    assert states == [{"stage": "reading"}]
    assert answer["ok"] is False and answer["kind"] == "input"


class Clock:
    def __init__(self):
        self.now = 0.0

    def __call__(self):
        return self.now


def test_progress_is_reported_at_each_stage_and_its_end_and_otherwise_five_times_a_second():
    clock, sent = Clock(), []
    progress = Progress(sent.append, interval=0.2, clock=clock)
    progress.stage("writing", total=100_000, parts=1)
    for face in range(1, 100_001):
        clock.now = face * 1e-5  # 100,000 faces in one second
        progress.advance(face, part=1)
    progress.advance(100_000, part=1)  # the end once, however often it is said
    done = [s["done"] for s in sent]
    assert done[0] == 0 and done[-1] == 100_000
    assert len(sent) == 1 + 4 + 1, done  # the start, one state every 0.2 s in between, the end
    assert all(s["stage"] == "writing" and s["total"] == 100_000 for s in sent)


def test_without_a_listener_progress_costs_nothing_and_says_nothing():
    progress = Progress()
    progress.stage("meshing", total=3, parts=1)
    progress.advance(3, part=1)  # nothing to report to: no error
