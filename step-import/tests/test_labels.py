"""Part labels an operator recognises: the STEP product name where it names something, else the
assembly's name, else the uploaded file's name (numbered when several solids share it)."""
import pytest

from step_import import convert, samples
from step_import.convert import meaningful


@pytest.mark.parametrize("product", ["", "(Unsaved)", "Open CASCADE STEP translator 7.5 1", "Rhino Product", "Body",
                                     "PartBody", "Solid1", "part 2"])
def test_a_product_name_that_names_nothing_gives_way_to_the_file_name(product):
    step = samples.write_step([(product, samples.block_shape())])
    result = convert(step, file_name="C:\\parts\\nema17-bracket.STEP")
    assert [p.label for p in result.parts] == ["nema17-bracket"]
    assert not meaningful(product)


def test_a_product_name_that_names_the_part_is_kept():
    for product in ("Bracket", "Body clamp", "Solid hinge", "Part A-17"):
        assert meaningful(product), product
    result = convert(samples.block(), file_name="whatever.step")
    assert [p.label for p in result.parts] == ["Block with hole and pocket"]


def test_several_solids_named_after_the_file_are_numbered_in_the_files_order():
    step = samples.write_step([("Body", samples.block_shape()), ("Body", samples.shaft_shape())])
    result = convert(step, file_name="fixture.stp")
    assert [p.label for p in result.parts] == ["fixture 1", "fixture 2"]


def test_without_a_file_name_a_nameless_part_is_a_part():
    step = samples.write_step([("(Unsaved)", samples.block_shape())])
    assert [p.label for p in convert(step).parts] == ["Part"]


def test_the_operators_name_wins():
    step = samples.write_step([("(Unsaved)", samples.block_shape())])
    assert [p.label for p in convert(step, "Clamp", file_name="x.step").parts] == ["Clamp"]


def test_nameless_parts_of_an_assembly_carry_the_assemblys_name():
    from OCP.gp import gp_Trsf
    step = samples.write_step([("Body", samples.block_shape()), ("", samples.shaft_shape())],
                              ("Gripper jaw set", [(0, gp_Trsf()), (1, gp_Trsf())]))
    result = convert(step, file_name="jaws.step")
    assert sorted(p.label for p in result.parts) == ["Gripper jaw set 1", "Gripper jaw set 2"]
