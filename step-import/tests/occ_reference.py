"""OpenCascade's own view of a STEP file, read with the plain STEPControl_Reader (not the
importer's XCAF path): the expected values the importer's output is checked against."""
from __future__ import annotations

import os
import tempfile

from OCP.BRepClass3d import BRepClass3d_SolidClassifier
from OCP.BRepGProp import BRepGProp
from OCP.BRepAdaptor import BRepAdaptor_Surface
from OCP.GeomAbs import GeomAbs_SurfaceType
from OCP.GProp import GProp_GProps
from OCP.STEPControl import STEPControl_Reader
from OCP.TopAbs import TopAbs_ShapeEnum, TopAbs_State
from OCP.TopExp import TopExp_Explorer
from OCP.TopoDS import TopoDS
from OCP.gp import gp_Pnt


def read_shape(step: bytes):
    fd, path = tempfile.mkstemp(suffix=".step")
    with os.fdopen(fd, "wb") as f:
        f.write(step)
    try:
        reader = STEPControl_Reader()
        reader.ReadFile(path)
        reader.TransferRoots()
        return reader.OneShape()
    finally:
        os.unlink(path)


def faces(shape):
    explorer = TopExp_Explorer(shape, TopAbs_ShapeEnum.TopAbs_FACE)
    while explorer.More():
        yield TopoDS.Face(explorer.Current())
        explorer.Next()


def planar_areas(shape) -> list[float]:
    """BRepGProp's area (from the B-rep, integrated to a relative error of 1e-7) and surface type of every face."""
    return [(BRepAdaptor_Surface(face).GetType(), face_area(face)) for face in faces(shape)]


def face_area(face) -> float:
    props = GProp_GProps()
    BRepGProp.SurfaceProperties_s(face, props, 1e-7)  # adaptive: the fixed-order default is 0.2 % off on B-spline discs
    return props.Mass()


def state(solid, point) -> str:
    classifier = BRepClass3d_SolidClassifier(solid, gp_Pnt(*point), 1e-7)
    s = classifier.State()
    return {TopAbs_State.TopAbs_IN: "in", TopAbs_State.TopAbs_OUT: "out", TopAbs_State.TopAbs_ON: "on"}.get(s, "unknown")


def volume(shape) -> float:
    """BRepGProp's volume of the solid (from the B-rep, not from any mesh)."""
    props = GProp_GProps()
    BRepGProp.VolumeProperties_s(shape, props)
    return props.Mass()
