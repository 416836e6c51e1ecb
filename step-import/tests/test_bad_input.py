"""Files the importer refuses, each with a message an operator can act on."""
import pytest

from step_import import Options, StepImportError, convert, samples


def refused(data: bytes, **kwargs) -> str:
    with pytest.raises(StepImportError) as e:
        convert(data, **kwargs)
    return str(e.value)


def test_not_a_step_file():
    assert "not a STEP file" in refused(b"solid cube\n  facet normal 0 0 1\nendsolid\n")  # an STL, say
    assert "not a STEP file" in refused(b"")
    assert "not a STEP file" in refused(b'@prefix cad: <http://kb.local/rest/kb/cad.owl#> .\n')


def test_truncated_file():
    whole = samples.block()
    assert "truncated" in refused(whole[: len(whole) // 2])
    assert "truncated" in refused(whole[:-40])


def test_step_framing_without_content():
    empty = b"ISO-10303-21;\nHEADER;\nFILE_DESCRIPTION((''),'2;1');\nENDSEC;\nDATA;\nENDSEC;\nEND-ISO-10303-21;\n"
    assert "no solid and no face" in refused(empty)


def test_a_file_without_solid_or_face():
    assert "no solid and no face" in refused(samples.wire_only())


def test_options_out_of_range():
    assert "relative deflection" in refused(samples.block(), options=Options(relative_deflection=0))
    assert "angular deflection" in refused(samples.block(), options=Options(angular_deflection=5))
