"""The committed demo part from STEP is what the maker and the converter produce, byte for byte."""
import os
import runpy

ROOT = os.path.normpath(os.path.join(os.path.dirname(__file__), "..", ".."))


def test_demo_step_file_and_its_turtle_regenerate_byte_for_byte():
    maker = runpy.run_path(os.path.join(ROOT, "step-import", "demo", "make_demo_parts.py"))
    files = maker["build"]()
    assert set(files) == {"step-import/demo/pillow-block.step", "ontologies/parts/pillow-block.ttl"}
    for rel, content in files.items():
        with open(os.path.join(ROOT, rel), "rb") as f:
            assert f.read() == content, f"{rel} differs from a fresh generation: run step-import/demo/make_demo_parts.py"


def test_demo_part_is_the_pillow_block(converted):
    with open(os.path.join(ROOT, "ontologies", "parts", "pillow-block.ttl")) as f:
        turtle = f.read()
    from ontobrep_graph import OntoBrep
    g = OntoBrep(turtle)
    [part] = g.parts()
    assert g.label(part) == "Pillow block"
    kinds = sorted(g.kind(face) for face in g.faces(part))
    assert kinds == ["CylindricalSurface"] * 3 + ["Plane"] * 10
