# The geometric conditions of planar faces, in ONE update so that every face is read once
# per evaluation (the plugin caches faces per evaluation; two files would read each face
# twice: ~0.3-0.5 s on a 3,000-face part). Two branches of a UNION:
#
# 1. TwoParallelPlanarFacesOutwards / TwoParallelPlanarFacesInwards.
#   Two planar faces of one object whose OUTWARD normals (the surface normal, negated for a
#   face with cad:hasForwardOrientation false) are antiparallel within 1 degree and whose
#   planes are apart. Outwards = they face away from each other (outside of a block),
#   Inwards = they face each other (walls of a slot). Parameters: cad:distanceEuclidean and
#   grasp:overlappingArea (kbf:overlappingArea: real face regions projected into one plane);
#   only pairs with overlap > 0 become conditions.
#
#   Not quadratic: the candidate pairs come from a hash join on a cell of the outward normal,
#   computed by the plugin (reading a face's plane once per evaluation, in Java, is several
#   times cheaper than the same arithmetic over its triples in SPARQL). Side 1 emits the 8
#   cells where a partner's outward normal can lie (kbf:partnerNormalCell, corners 0..7), side
#   2 the cell of its own (kbf:outwardNormalCell); the cells are twice as wide as the tolerance
#   allows a partner to stray, so the join misses no pair (see local.kb.grasp.brep.NormalCells).
#   kbf:antiparallelGap then makes the exact angle test and gives the signed distance of the
#   planes along face 1's outward normal (> 0: the faces face each other); it stays unbound
#   for every candidate that is not a pair. Sub-selects make RDF4J use a hash join here.
#   Pairs that already have their condition are skipped, so a second run adds nothing.
#
# 2. PlanarFaceOutwards.
#   Geometric condition PlanarFaceOutwards for EVERY planar face (whatever its orientation
#   flag: the thesis's listing only took forward faces), parameter cad:area = the real face
#   area (holes and curved boundaries included) from the plugin function kbf:faceArea.
#   A face whose area cannot be computed still gets its condition, without cad:area; the
#   matching then fails its area check ("missing value") instead of hiding the face.
#   Existing conditions are skipped.
#
# Condition IRIs follow docs/design.md: minted in the namespace of the (first) face, e.g.
# <…/bearing-ring.owl#PlanarFaceOutwards_Face3>, <…#TwoParallelPlanarFacesOutwards_Face1-Face2>
# (faces ordered by IRI string), never from local names alone.
#
# One object: a client may insert `VALUES ?object { <iri> }` at each `#@restrict ?object`
# line. Unchanged, the update annotates every object in the store. Idempotent.
PREFIX rdf: <http://www.w3.org/1999/02/22-rdf-syntax-ns#>
PREFIX cad: <http://kb.local/rest/kb/cad.owl#>
PREFIX grasp: <http://kb.local/rest/kb/bd-thesis-dev.owl#>
PREFIX smerobotics: <http://kb.local/rest/kb/smerobotics.owl#>
PREFIX kbf: <http://kb.local/rest/kb/functions#>

INSERT {
  ?oppositeNormal1 grasp:isOppositeDirectionOf ?oppositeNormal2 .
  ?oppositeNormal2 grasp:isOppositeDirectionOf ?oppositeNormal1 .
  ?f1 ?parallelism ?f2 .
  ?f2 ?parallelism ?f1 .
  ?condition rdf:type ?conditionClass ;
    cad:contains ?f1 , ?f2 ;
    cad:distanceEuclidean ?distance ;
    grasp:overlappingArea ?overlappingArea .

  ?planarCondition rdf:type grasp:PlanarFaceOutwards ;
    cad:contains ?face ;
    cad:area ?area .
}
WHERE {
  {
    {
      SELECT ?object ?f1 ?cell
      WHERE {
        {
          # its own sub-select, so that the faces are found once and not once per corner
          SELECT ?object ?f1
          WHERE {
            #@restrict ?object
            ?object smerobotics:shape ?compound1 .
            ?compound1 cad:contains ?solid1 .
            ?solid1 cad:boundedBy ?shell1 .
            ?shell1 cad:contains ?f1 .
            ?f1 cad:representedBy ?plane1 .
            ?plane1 rdf:type cad:Plane .
          }
        }
        VALUES ?corner { 0 1 2 3 4 5 6 7 }
        BIND (kbf:partnerNormalCell(?f1, 1.0, ?corner) AS ?cell)
        FILTER (BOUND(?cell)) # a plane without a normal: no key (an unbound key would join everything)
      }
    }
    {
      SELECT ?object ?f2 ?cell
      WHERE {
        #@restrict ?object
        ?object smerobotics:shape ?compound2 .
        ?compound2 cad:contains ?solid2 .
        ?solid2 cad:boundedBy ?shell2 .
        ?shell2 cad:contains ?f2 .
        ?f2 cad:representedBy ?plane2 .
        ?plane2 rdf:type cad:Plane .
        BIND (kbf:outwardNormalCell(?f2, 1.0) AS ?cell)
        FILTER (BOUND(?cell))
      }
    }
    FILTER (STR(?f1) < STR(?f2))
    BIND (kbf:antiparallelGap(?f1, ?f2, 1.0) AS ?gap)
    FILTER (ABS(?gap) > 0.000001)
    BIND (ABS(?gap) AS ?distance)
    BIND (IF(?gap > 0, grasp:TwoParallelPlanarFacesInwards, grasp:TwoParallelPlanarFacesOutwards) AS ?conditionClass)
    BIND (IF(?gap > 0, grasp:isFrontToFrontParallelTo, grasp:isBackToBackParallelTo) AS ?parallelism)
    # skip pairs annotated before, ahead of the costly part, so a second run computes nothing
    FILTER NOT EXISTS { ?existing cad:contains ?f1 , ?f2 ; a ?conditionClass }
    BIND (kbf:overlappingArea(?f1, ?f2) AS ?overlappingArea)
    FILTER (?overlappingArea > 0)
    # the surface normals themselves are opposite only when both faces have the same orientation
    # (a filtered OPTIONAL rather than IF(…, ?n1, ?unbound): RDF4J 5.0's LMDB store fails on the latter)
    OPTIONAL { ?f1 cad:hasForwardOrientation ?forward1 }
    OPTIONAL { ?f2 cad:hasForwardOrientation ?forward2 }
    OPTIONAL {
      ?f1 cad:representedBy/cad:directionNormal ?oppositeNormal1 .
      ?f2 cad:representedBy/cad:directionNormal ?oppositeNormal2 .
      FILTER (COALESCE(?forward1, true) = COALESCE(?forward2, true))
    }
    # docs/design.md's rule: in the namespace of the first face (faces ordered by IRI), never from local
    # names alone (parts of different files share local names such as Face1)
    BIND (IRI(CONCAT(IF(CONTAINS(STR(?f1), "#"), CONCAT(STRBEFORE(STR(?f1), "#"), "#"), REPLACE(STR(?f1), "[^/]*$", "")),
        STRAFTER(STR(?conditionClass), "#"),
        "_", IF(CONTAINS(STR(?f1), "#"), STRAFTER(STR(?f1), "#"), REPLACE(STR(?f1), "^.*/", "")),
        "-", IF(CONTAINS(STR(?f2), "#"), STRAFTER(STR(?f2), "#"), REPLACE(STR(?f2), "^.*/", "")))) AS ?condition)
  }
  UNION
  {
    #@restrict ?object
    ?object smerobotics:shape ?compound .
    ?compound cad:contains ?solid .
    ?solid cad:boundedBy ?shell .
    ?shell cad:contains ?face .
    ?face cad:representedBy ?plane .
    ?plane rdf:type cad:Plane .
    BIND (IRI(CONCAT(IF(CONTAINS(STR(?face), "#"), CONCAT(STRBEFORE(STR(?face), "#"), "#"), REPLACE(STR(?face), "[^/]*$", "")),
        "PlanarFaceOutwards_", IF(CONTAINS(STR(?face), "#"), STRAFTER(STR(?face), "#"), REPLACE(STR(?face), "^.*/", "")))) AS ?planarCondition)
    FILTER NOT EXISTS { ?planarCondition cad:contains ?face }
    BIND (kbf:faceArea(?face) AS ?area)
  }
}
