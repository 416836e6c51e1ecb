"""IRIs: one namespace per file, from its content, and the same file gives the same Turtle."""
import hashlib

from rdflib import RDF, URIRef

from step_import import convert, samples


def test_same_file_same_turtle_and_iris():
    data = samples.block()
    first, second = convert(data), convert(data)
    assert first.turtle == second.turtle
    digest = hashlib.sha256(data).hexdigest()
    assert first.namespace == f"http://kb.local/rest/kb/cad/block-with-hole-and-pocket-{digest[:16]}.owl#"


def test_every_minted_iri_is_in_the_files_namespace(converted):
    c = converted("assembly")
    ns = c.result.namespace
    ontology = URIRef(ns[:-1])
    for s in set(c.graph.g.subjects()):
        assert s == ontology or str(s).startswith(ns), s


def test_different_files_never_share_a_namespace():
    namespaces = {convert(make()).namespace for make in (samples.block, samples.block_inch, samples.shaft, samples.plate)}
    assert len(namespaces) == 4


def test_the_name_labels_the_part_and_leaves_the_iris_alone():
    data = samples.shaft()
    plain, named = convert(data), convert(data, "Operator's shaft \"A\"")
    assert plain.namespace == named.namespace
    assert named.parts[0].label == "Operator's shaft \"A\""
    assert 'rdfs:label "Operator\'s shaft \\"A\\""' in named.turtle


def test_several_parts_are_labelled_under_the_name(converted):
    result = convert(samples.assembly(), "Gripper test fixture")
    assert sorted(p.label for p in result.parts) == ["Gripper test fixture: Base", "Gripper test fixture: Pin"]
