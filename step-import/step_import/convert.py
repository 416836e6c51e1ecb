"""STEP bytes → OntoBREP Turtle: the parts of a file, their labels, IRIs and placements.

- Each distinct solid of the file is one ``smerobotics:Part``, labelled from its STEP
  product name (with an index where names repeat, e.g. "Bolt 1", "Bolt 2"). A solid that
  occurs several times (the same product placed four times by an assembly) is ONE part;
  each occurrence is kept as a ``smerobotics:PartOccurrence`` of the file's
  ``smerobotics:Assembly`` with its ``swdl:transformation`` (4×4, mm) in the assembly's frame.
- IRIs: one namespace per file, ``http://kb.local/rest/kb/cad/<name>-<hash>.owl#`` where
  <hash> is the start of the file's SHA-256 and <name> a slug of its top product's name:
  importing the same file again gives the same IRIs (the upload path can refuse or replace
  it), and two files never share one (docs/design.md's IRI rule: local names such as Part1 or
  Face1 are unique only within a file).
"""
from __future__ import annotations

import hashlib
import itertools
import re
import time
import unicodedata
from dataclasses import dataclass, field

from OCP.BRep import BRep_Builder, BRep_Tool
from OCP.TopAbs import TopAbs_ShapeEnum
from OCP.TopExp import TopExp_Explorer
from OCP.TopLoc import TopLoc_Location
from OCP.TopoDS import TopoDS, TopoDS_Compound, TopoDS_Shell, TopoDS_Solid

from . import reading
from .merging import Merged, merge_faces
from .errors import StepImportError
from .ontobrep import Counters, PartStats, PartWriter, shape_map, size_of
from .progress import Progress
from .binary_rdf import BinaryRdfWriter
from .turtle import CAD, SMEROBOTICS, TurtleWriter, double, string

S = TopAbs_ShapeEnum
NAMESPACE_BASE = "http://kb.local/rest/kb/cad/"
HASH_CHARS = 16
# local names the OntoBREP writer mints: an object may not take one of them
MINTED = re.compile(r"(Compound|Solid|Shell|Face|Wire|Edge|Vertex|Point|Direction|Plane|CylindricalSurface|"
                    r"ConicalSurface|SphericalSurface|ToroidalSurface|FreeformSurface|Line|Circle|Ellipse|"
                    r"FreeformCurve|Triangulation|Triangle|Occurrence|Transformation)\d+\Z")


@dataclass
class Options:
    relative_deflection: float = 0.001   # linear mesh deflection as a fraction of the part's bounding-box diagonal
    angular_deflection: float = 0.1      # radians: BRepMesh then cuts a circle into ~126 segments (planar areas within ~0.05 %)
    parallel: bool = False               # BRepMesh threads per part: no faster on 2 cores shared with the store
    binary: bool = False                 # RDF4J's binary RDF instead of Turtle (what the GUI uploads: read 7x faster)
    merge_faces: bool = True             # faces on one surface joined into one (merging.py); off: as the file splits them

    def check(self) -> None:
        if not (0 < self.relative_deflection <= 0.1):
            raise StepImportError(f"the relative deflection must be in (0, 0.1], got {self.relative_deflection}")
        if not (0 < self.angular_deflection <= 1.0):
            raise StepImportError(f"the angular deflection must be in (0, 1] rad, got {self.angular_deflection}")


@dataclass
class PartSummary:
    iri: str
    label: str
    stats: PartStats


@dataclass
class Result:
    document: bytes                      # the parts as OntoBREP, in media_type
    media_type: str                      # text/turtle (UTF-8), or application/x-binary-rdf (Options.binary)
    namespace: str
    parts: list[PartSummary]
    warnings: list[str] = field(default_factory=list)
    # what the conversion did that an operator may want to know (faces joined, surfaces recognised)
    report: list[str] = field(default_factory=list)
    assembly: str | None = None
    timings: dict[str, float] = field(default_factory=dict)  # seconds: read (STEP into shapes), mesh, write

    @property
    def turtle(self) -> str:
        if self.media_type != TurtleWriter.media_type:
            raise ValueError(f"this conversion was written as {self.media_type}, not Turtle")
        return self.document.decode("utf-8")


@dataclass
class _Part:
    product: reading.Product
    solid: object             # TopoDS_Solid (or a solid holding an open shell)
    closed: bool
    instances: list           # TopLoc_Location of each copy of the solid in the product's frame
    base_label: str
    label: str = ""
    local: str = ""


def slug(text: str) -> str:
    ascii_text = unicodedata.normalize("NFKD", text).encode("ascii", "ignore").decode()
    return re.sub(r"[^a-z0-9]+", "-", ascii_text.lower()).strip("-")[:40].strip("-")


def camel(text: str) -> str:
    ascii_text = unicodedata.normalize("NFKD", text).encode("ascii", "ignore").decode()
    words = re.findall(r"[A-Za-z0-9]+", ascii_text)
    name = "".join(w[:1].upper() + w[1:] for w in words)[:60]
    if not name or name[0].isdigit():
        name = "Part" + name
    return name


def _explore(shape, kind):
    explorer = TopExp_Explorer(shape, kind)
    while explorer.More():
        yield explorer.Current()
        explorer.Next()


def _parts_of(product: reading.Product, warnings: list[str]) -> list[_Part]:
    """The distinct solids of a product (copies of one solid at other places are instances), or,
    for a product of faces only (a surface model), one stand-in solid holding them."""
    parts: list[_Part] = []
    for shape in _explore(product.shape, S.TopAbs_SOLID):
        for part in parts:
            if part.solid.IsPartner(shape):
                part.instances.append(shape.Location())
                break
        else:
            parts.append(_Part(product, TopoDS.Solid(shape), True, [shape.Location()], product.name))
    faces = shape_map(product.shape, S.TopAbs_FACE)
    if parts:
        in_solids = shape_map(_compound([p.solid for p in parts]), S.TopAbs_FACE).Size()
        if faces.Size() > in_solids:
            warnings.append(f'{faces.Size() - in_solids} face(s) of product "{product.name or "Part"}" lie outside its '
                            f'solids and are not imported')
        return parts
    if faces.Size() == 0:
        return []
    builder = BRep_Builder()
    shell, solid = TopoDS_Shell(), TopoDS_Solid()
    builder.MakeShell(shell)
    for i in range(1, faces.Size() + 1):
        builder.Add(shell, faces.FindKey(i))
    builder.MakeSolid(solid)
    builder.Add(solid, shell)
    # a closed surface model bounds a volume like a solid: its orientation can be checked the same way
    return [_Part(product, solid, BRep_Tool.IsClosed_s(shell), [TopLoc_Location()], product.name)]


def _compound(shapes):
    builder = BRep_Builder()
    compound = TopoDS_Compound()
    builder.MakeCompound(compound)
    for shape in shapes:
        builder.Add(compound, shape)
    return compound


# product names that name nothing: left empty, "(Unsaved)", a translator's or a CAD system's
# default ("Open CASCADE STEP translator 7.5 1", "Rhino Product", "Body", "PartBody", "Solid1")
GENERIC_NAME = re.compile(
    r"\A(?:\(?(?:unsaved|untitled|unnamed|no ?name|none|default|null)\)?"
    r"|.*\btranslator\b.*|rhino product|(?:body|part|part ?body|solid|product|component|shape|mesh|main body)[\s_-]*\d*)\Z",
    re.IGNORECASE)


def meaningful(name: str | None) -> bool:
    """Whether a STEP product name names the part (and is no exporter's default)."""
    return bool(name and name.strip() and not GENERIC_NAME.match(name.strip()))


def file_label(file_name: str | None) -> str | None:
    """The label a file's name gives ("nema17-bracket.STEP" → "nema17-bracket"), None for none."""
    if not file_name:
        return None
    base = re.split(r"[\\/]", file_name.strip())[-1]
    stem = re.sub(r"\.(step|stp|p21)\Z", "", base, flags=re.IGNORECASE).strip()
    return stem or None


def _label_parts(parts: list[_Part], name: str | None, fallback: str) -> None:
    """Labels: the product name where it names something, else ``fallback`` (the assembly's name,
    the file's name); several parts of one label are numbered in the file's order ("Bolt 1",
    "Bolt 2"); with ``name`` (given by the operator) one part takes it, several are "name: label"."""
    for part in parts:
        if not meaningful(part.base_label):
            part.base_label = fallback
    counts: dict[str, int] = {}
    for part in parts:
        counts[part.base_label] = counts.get(part.base_label, 0) + 1
    seen: dict[str, int] = {}
    for part in parts:
        base = part.base_label
        if counts[base] > 1:
            seen[base] = seen.get(base, 0) + 1
            base = f"{base} {seen[base]}"
        part.label = base
    if name:
        if len(parts) == 1:
            parts[0].label = name
        else:
            for part in parts:
                part.label = f"{name}: {part.label}"


def _local_names(labels: list[str]) -> list[str]:
    taken: set[str] = set()
    names = []
    for label in labels:
        base = camel(label)
        if MINTED.match(base):
            base += "Part"
        name, k = base, 1
        while name in taken:
            k += 1
            name = f"{base}_{k}"
        taken.add(name)
        names.append(name)
    return names


def _matrix(out: TurtleWriter | BinaryRdfWriter, term: str, location: TopLoc_Location) -> None:
    trsf = location.Transformation()
    pairs = []
    for row in range(1, 4):
        for col in range(1, 5):
            pairs.append((f"cad:a{row}{col}", double(trsf.Value(row, col))))
    pairs += [("cad:a41", double(0)), ("cad:a42", double(0)), ("cad:a43", double(0)), ("cad:a44", double(1))]
    out.block(term, "cad:TransformationMatrix", pairs)


def _join_faces(parts: list[_Part], options: Options, progress: Progress) -> list[Merged]:
    """Joins the faces on one surface of every part (merging.py), which then holds the joined solid."""
    before = [shape_map(part.solid, S.TopAbs_FACE).Size() for part in parts]
    progress.stage("joining faces", total=sum(before), parts=len(parts))
    joined = []
    for k, part in enumerate(parts):
        merged = merge_faces(part.solid) if options.merge_faces else Merged(part.solid, 0, 0)
        part.solid = merged.shape
        joined.append(merged)
        progress.advance(sum(before[:k + 1]), part=k + 1)
    return joined


def convert(data: bytes, name: str | None = None, options: Options | None = None, file_name: str | None = None,
            progress: Progress | None = None) -> Result:
    """``name``: the label the operator gives (the part's, or the assembly's); ``file_name``: the
    uploaded file's name, what parts are labelled after when the file names them with nothing;
    ``progress`` hears how far the conversion is (progress.py)."""
    options = options or Options()
    options.check()
    progress = progress or Progress()
    name = (name or "").strip() or None
    started = time.perf_counter()
    progress.stage("reading")
    content = reading.read(data)
    read_seconds = time.perf_counter() - started
    warnings: list[str] = []
    parts = [p for product in content.products for p in _parts_of(product, warnings)]
    if not parts:
        raise StepImportError("the STEP file contains no solid and no face: there is nothing to grasp")
    assembly_name = next((a.name for a in content.assemblies if meaningful(a.name)), None)
    _label_parts(parts, name, assembly_name or file_label(file_name) or "Part")
    digest = hashlib.sha256(data).hexdigest()
    top = (content.assemblies[0].name if content.assemblies else parts[0].product.name) or "step-part"
    stem = f"{slug(top) or 'step-part'}-{digest[:HASH_CHARS]}"
    namespace = f"{NAMESPACE_BASE}{stem}.owl#"
    assembly_label = name or assembly_name or file_label(file_name) or "Assembly"
    locals_ = _local_names([p.label for p in parts] + [assembly_label])
    for part, local in zip(parts, locals_):
        part.local = local

    out = BinaryRdfWriter(namespace) if options.binary else TurtleWriter(namespace)
    out.comment(f"Converted from a STEP file (SHA-256 {digest}) by step-import (see step-import/README.md).")
    out.comment(f"Mesh deflection: {options.relative_deflection:g} of each part's size, {options.angular_deflection:g} rad.")
    ontology = f"<{namespace[:-1]}>"
    out.block(ontology, "owl:Ontology", [
        ("owl:imports", "<http://kb.local/rest/kb/cad.owl>, <http://kb.local/rest/kb/smerobotics.owl>"),
        ("rdfs:label", string(f"{assembly_label if len(parts) > 1 else parts[0].label} (OntoBREP from STEP)")),
        ("rdfs:comment", string(f"Converted from a STEP file with SHA-256 {digest}.")),
    ])
    counters = Counters()
    summaries: list[PartSummary] = []
    joined = _join_faces(parts, options, progress)
    writers = [PartWriter(out, counters, max(size_of(part.solid) * options.relative_deflection, 1e-6),
                          options.angular_deflection, options.parallel) for part in parts]
    # the faces of the parts before each part: the stages count the file's faces
    faces_before = list(itertools.accumulate((shape_map(part.solid, S.TopAbs_FACE).Size() for part in parts), initial=0))
    progress.stage("meshing", total=faces_before[-1], parts=len(parts))
    for k, (part, writer) in enumerate(zip(parts, writers)):
        writer.mesh(part.solid, lambda done, k=k: progress.advance(faces_before[k] + done, part=k + 1))
    progress.stage("writing", total=faces_before[-1], parts=len(parts))
    bodies: list[tuple[_Part, PartWriter]] = []
    for k, (part, writer, merged) in enumerate(zip(parts, writers, joined)):
        if merged.error:
            warnings.append(f'the faces of part "{part.label}" that lie on one surface could not be joined '
                            f'({merged.error}): they are imported as the file splits them')
        object_term = out.local(part.local)
        # the object first, then its shape
        compound = out.local(counters.next("Compound"))
        out.block(object_term, "smerobotics:Part", [("rdfs:label", string(part.label)), ("smerobotics:shape", compound)])
        writer.write(part.solid, part.closed, compound, lambda done, k=k: progress.advance(faces_before[k] + done, part=k + 1))
        writer.stats.merged_faces = merged.merged
        bodies.append((part, writer))
        summaries.append(PartSummary(namespace + part.local, part.label, writer.stats))
        if not part.closed:
            warnings.append(f'part "{part.label}" is made of faces that do not close into a solid: '
                            f'its outward normals are as the file orients its faces')
        for face in writer.stats.untriangulated:
            warnings.append(f'{face} of part "{part.label}" could not be triangulated by OpenCascade: '
                            f'it is imported without triangles (not drawn, no area)')

    report = [line for part, writer in bodies for line in _report(part.label, writer.stats)]
    assembly_iri = None
    if content.assemblies or any(len(p.instances) > 1 for p in parts):
        assembly_iri = _write_assembly(out, content, parts, locals_[-1], assembly_label, counters)
    for w in warnings:
        out.comment("warning: " + w)
    document = out.render()
    mesh_seconds = sum(s.stats.mesh_seconds for s in summaries)
    total = time.perf_counter() - started
    timings = {"read": read_seconds, "mesh": mesh_seconds, "write": total - read_seconds - mesh_seconds}
    return Result(document, out.media_type, namespace, summaries, warnings, report, assembly_iri, timings)


# OntoBREP's analytic surface classes in words (singular, plural)
WORDS = {"Plane": ("plane", "planes"), "CylindricalSurface": ("cylinder", "cylinders"), "ConicalSurface": ("cone", "cones"),
         "SphericalSurface": ("sphere", "spheres"), "ToroidalSurface": ("torus", "tori")}
# the free-form surface kinds a file writes (step_import.surfaces.FREEFORM_KINDS) in words
FREEFORM_WORDS = {"BSplineSurface": ("B-spline", "B-splines"), "BezierSurface": ("Bézier surface", "Bézier surfaces"),
                  "SurfaceOfRevolution": ("surface of revolution", "surfaces of revolution"),
                  "SurfaceOfExtrusion": ("surface of extrusion", "surfaces of extrusion"),
                  "OffsetSurface": ("offset surface", "offset surfaces")}


def _report(label: str, stats: PartStats) -> list[str]:
    """What the conversion did to one part, in words (the GUI shows them after an upload)."""
    lines = []
    if stats.merged_faces:
        n = stats.merged_faces
        lines.append(f'{label}: {n} face{"s" if n != 1 else ""} of the file lay on one surface with others and '
                     f'{"were" if n != 1 else "was"} joined to {"them" if n != 1 else "it"} '
                     f'(a cylinder written in halves is one face): {stats.faces} faces')
    if stats.recognised:
        n = stats.recognised
        kinds = ", ".join(f"{k} {WORDS[kind][k != 1]}" for kind, k in sorted(stats.recognised_as.items(), key=lambda e: (-e[1], e[0])))
        written = ", ".join(f"{k} {FREEFORM_WORDS.get(kind, ('other surface', 'other surfaces'))[k != 1]}"
                            for kind, k in sorted(stats.recognised_from.items(), key=lambda e: (-e[1], e[0])))
        lines.append(f'{label}: {n} face{"s" if n != 1 else ""} written as free-form surface{"s" if n != 1 else ""} ({written}) '
                     f'{"were" if n != 1 else "was"} recognised as what {"they are" if n != 1 else "it is"}: {kinds}')
    if stats.remeshed:
        n = len(stats.remeshed)
        lines.append(f'{label}: OpenCascade\'s mesher left {n} face{"s" if n != 1 else ""} without triangles; '
                     f'meshed again on {"their" if n != 1 else "its"} own: {", ".join(stats.remeshed)}')
    if stats.open_edges:
        lines.append(f'{label}: the triangle mesh is open along {stats.open_edges} triangle side{"s" if stats.open_edges != 1 else ""}'
                     + (f' ({", ".join(stats.untriangulated)} without triangles)' if stats.untriangulated else '')
                     + ': the collision checks see gaps there, and the volume (so the mass) is approximate')
    return lines


def _write_assembly(out, content, parts, local, label, counters) -> str:
    """The file's placements: every occurrence of every part in the top assembly's frame."""
    by_product: dict[str, list[_Part]] = {}
    for part in parts:
        by_product.setdefault(part.product.key, []).append(part)
    placements = [(key, loc) for a in content.assemblies for key, loc in a.placements]
    placed = {key for key, _ in placements}
    # products not below any assembly (loose shapes beside it) stand where the file puts them
    for key in by_product:
        if key not in placed:
            placements.append((key, TopLoc_Location()))
    occurrences = []
    for key, loc in placements:
        for part in by_product.get(key, []):
            # copies of the solid inside the product: placed relative to the copy that was written
            first_inverse = part.instances[0].Inverted()
            for instance in part.instances:
                occurrences.append((part, loc.Multiplied(instance).Multiplied(first_inverse)))
    terms = []
    for part, loc in occurrences:
        occurrence = out.local(counters.next("Occurrence"))
        matrix = out.local(counters.next("Transformation"))
        out.block(occurrence, "smerobotics:PartOccurrence", [("smerobotics:occurrenceOf", out.local(part.local)),
                                                            ("swdl:transformation", matrix)])
        _matrix(out, matrix, loc)
        terms.append(occurrence)
    out.block(out.local(local), "smerobotics:Assembly", [("rdfs:label", string(label))] +
              [("smerobotics:hasOccurrence", ", ".join(terms[k:k + 8])) for k in range(0, len(terms), 8)])
    return out.namespace + local
