"""Reading a STEP file: its products (the distinct shapes) and where the assembly places them.

OpenCascade's XCAF reader keeps what a plain shape reader loses: the STEP product names and
the assembly structure (which product occurs where). Lengths come out in millimetres
whatever the file's unit: the XCAF document is set to millimetres before the transfer and
OpenCascade scales the file's inch or metre values into it.
"""
from __future__ import annotations

import os
import tempfile
from dataclasses import dataclass, field

from OCP.IFSelect import IFSelect_RetDone, IFSelect_RetVoid
from OCP.Interface import Interface_Static
from OCP.STEPCAFControl import STEPCAFControl_Reader
from OCP.STEPControl import STEPControl_Controller
from OCP.TCollection import TCollection_AsciiString, TCollection_ExtendedString
from OCP.TDF import TDF_Label, TDF_Tool
from OCP.TDataStd import TDataStd_Name
from OCP.TDocStd import TDocStd_Document
from OCP.TopLoc import TopLoc_Location
from OCP.TopoDS import TopoDS_Shape
from OCP.UnitsMethods import UnitsMethods_LengthUnit
from OCP.XCAFApp import XCAFApp_Application
from OCP.XCAFDoc import XCAFDoc_DocumentTool, XCAFDoc_ShapeTool
from OCP.collections import Sequence_TDF_Label

from .errors import StepImportError

STEP_MAGIC = b"ISO-10303-21;"
STEP_END = b"END-ISO-10303-21;"

STEPControl_Controller.Init_s()  # registers the STEP parameters (units, …) of Interface_Static
Interface_Static.SetCVal_s("xstep.cascade.unit", "MM")


@dataclass
class Product:
    """A STEP product with a shape of its own (an XCAF simple-shape label)."""
    key: str             # the label's entry, e.g. "0:1:1:2"
    name: str            # the STEP product name ("" when the file gives none)
    shape: TopoDS_Shape  # in the product's own frame, millimetres


@dataclass
class Assembly:
    """A top-level STEP assembly: every occurrence of a product below it, placed in the assembly's frame."""
    name: str
    placements: list[tuple[str, TopLoc_Location]] = field(default_factory=list)  # (product key, placement)


@dataclass
class StepContent:
    products: list[Product]    # in the order the file's structure is walked
    assemblies: list[Assembly]


def check_framing(data: bytes) -> None:
    """Refuses what is not a whole STEP (ISO 10303-21) file before OpenCascade sees it."""
    head = data[:4096].lstrip(b"\xef\xbb\xbf \t\r\n")
    if not head.startswith(STEP_MAGIC):
        raise StepImportError("not a STEP file: a STEP file (ISO 10303-21) begins with 'ISO-10303-21;'")
    tail = data[-4096:].rstrip(b" \t\r\n\x00\x1a")
    if not tail.endswith(STEP_END):
        raise StepImportError("the STEP file is truncated: it does not end with 'END-ISO-10303-21;'")


def read(data: bytes) -> StepContent:
    """Parses and transfers a STEP file held in memory."""
    check_framing(data)
    # the reader wants a file name; the temporary file lives only for the read
    fd, path = tempfile.mkstemp(suffix=".step", prefix="step-import-")
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(data)
        return read_file(path)
    finally:
        os.unlink(path)


def read_file(path: str) -> StepContent:
    app = XCAFApp_Application.GetApplication_s()
    doc = TDocStd_Document(TCollection_ExtendedString("MDTV-XCAF"))
    app.InitDocument(doc)
    try:
        XCAFDoc_DocumentTool.SetLengthUnit_s(doc, 1.0, UnitsMethods_LengthUnit.UnitsMethods_LengthUnit_Millimeter)
        reader = STEPCAFControl_Reader()
        reader.SetNameMode(True)
        for off in (reader.SetColorMode, reader.SetLayerMode, reader.SetPropsMode, reader.SetGDTMode,
                    reader.SetMatMode, reader.SetViewMode, reader.SetSHUOMode):
            off(False)  # only shapes, names and placements are imported
        status = reader.ReadFile(path)
        if status != IFSelect_RetDone:
            detail = "it holds no entities" if status == IFSelect_RetVoid else "its syntax is broken"
            raise StepImportError(f"OpenCascade cannot read this STEP file: {detail} ({status.name})")
        if not reader.Transfer(doc):
            raise StepImportError("the STEP file contains no solid and no face that OpenCascade can translate: "
                                  "there is nothing to grasp")
        return _content(XCAFDoc_DocumentTool.ShapeTool_s(doc.Main()))
    finally:
        doc.Main().ForgetAllAttributes(True)  # frees the shapes the document holds (no Close: it was never opened in the application)


def _content(tool: XCAFDoc_ShapeTool) -> StepContent:
    products: dict[str, Product] = {}
    assemblies: list[Assembly] = []
    free = Sequence_TDF_Label()
    tool.GetFreeShapes(free)
    for i in range(1, free.Size() + 1):
        label = free.Value(i)
        if XCAFDoc_ShapeTool.IsAssembly_s(label):
            assembly = Assembly(_name(label))
            _walk(label, TopLoc_Location(), products, assembly)
            assemblies.append(assembly)
        else:
            _product(label, products)
    return StepContent(list(products.values()), assemblies)


def _walk(label: TDF_Label, placement: TopLoc_Location, products: dict[str, Product], assembly: Assembly) -> None:
    """Collects every product occurrence below an assembly label with its placement in the top frame."""
    components = Sequence_TDF_Label()
    XCAFDoc_ShapeTool.GetComponents_s(label, components, False)
    for i in range(1, components.Size() + 1):
        component = components.Value(i)
        referred = TDF_Label()
        if not XCAFDoc_ShapeTool.GetReferredShape_s(component, referred):
            continue
        here = placement.Multiplied(XCAFDoc_ShapeTool.GetLocation_s(component))
        if XCAFDoc_ShapeTool.IsAssembly_s(referred):
            _walk(referred, here, products, assembly)
        else:
            product = _product(referred, products)
            if product is not None:
                assembly.placements.append((product.key, here))


def _product(label: TDF_Label, products: dict[str, Product]) -> Product | None:
    key = _entry(label)
    if key not in products:
        shape = XCAFDoc_ShapeTool.GetShape_s(label)
        if shape.IsNull():
            return None
        products[key] = Product(key, _name(label), shape)
    return products[key]


def _entry(label: TDF_Label) -> str:
    text = TCollection_AsciiString()
    TDF_Tool.Entry_s(label, text)
    return text.ToCString()


def _name(label: TDF_Label) -> str:
    attribute = TDataStd_Name()
    if label.FindAttribute(TDataStd_Name.GetID_s(), attribute):
        return attribute.Get().ToExtString().strip()
    return ""
