# The part's stable resting placements on the table (docs/design.md "Placement, physical facts and
# the arm"): the faces of its convex hull on which it rests with the centre of mass above the
# support polygon, ranked by how likely it comes to rest so (kbf:restingPlacements, in the plugin:
# the hull, the solid angles and the tipping are no work for SPARQL). The 12 most stable are
# stored, rank 1 first; the planner plans for the object's grasp:chosenPlacement, else rank 1.
# Gripper links are no parts: they get none.
#
# IRIs: in the namespace of the object's shape (where its faces, conditions and grasp modes are, so
# that deleting the part leaves nothing in that namespace), <namespace><object local name>
# _RestingPlacement<rank>, its matrix + "_Transformation"; the same shape gives the same
# placements, so a chosen placement keeps pointing at its face after annotating again.
#
# One object: insert `VALUES ?object { <iri> }` at every `#@restrict ?object` line.
# Unchanged, every part is annotated. Idempotent.
PREFIX cad: <http://kb.local/rest/kb/cad.owl#>
PREFIX grasp: <http://kb.local/rest/kb/bd-thesis-dev.owl#>
PREFIX smerobotics: <http://kb.local/rest/kb/smerobotics.owl#>
PREFIX swdl: <http://kb.local/rest/kb/swdl.owl#>
PREFIX kbf: <http://kb.local/rest/kb/functions#>

# 1. the object's earlier placements (its shape may have changed since)
DELETE { ?placement ?p ?o . ?matrix ?mp ?mo }
WHERE {
  #@restrict ?object
  ?placement grasp:placementOf ?object ; ?p ?o .
  OPTIONAL { ?placement grasp:transformation ?matrix . ?matrix ?mp ?mo }
} ;

# 2. the placements: one row per placement with its matrix, one per support face (?j from the
#    digits ?d1 ?d0: up to 99 faces on the table)
INSERT {
  ?placement a grasp:RestingPlacement ;
    grasp:placementOf ?object ;
    grasp:stabilityRank ?rank ;
    grasp:stability ?stability ;
    grasp:tippingAngle ?tipping ;
    grasp:transformation ?matrix ;
    grasp:supportFace ?face .
  ?matrix a cad:TransformationMatrix ;
    cad:a11 ?a11 ; cad:a12 ?a12 ; cad:a13 ?a13 ; cad:a14 ?a14 ;
    cad:a21 ?a21 ; cad:a22 ?a22 ; cad:a23 ?a23 ; cad:a24 ?a24 ;
    cad:a31 ?a31 ; cad:a32 ?a32 ; cad:a33 ?a33 ; cad:a34 ?a34 ;
    cad:a41 ?a41 ; cad:a42 ?a42 ; cad:a43 ?a43 ; cad:a44 ?a44 .
}
WHERE {
  {
    #@restrict ?object
    ?object smerobotics:shape ?compound .
    FILTER NOT EXISTS { ?chainNode swdl:succeedingLink|swdl:succeedingJoint ?object }
    BIND (kbf:restingPlacements(?object) AS ?list)
    VALUES ?rank { 1 2 3 4 5 6 7 8 9 10 11 12 }
    FILTER (?rank <= kbf:placementValue(?list, "count"))
    BIND (IF(CONTAINS(STR(?compound), "#"), CONCAT(STRBEFORE(STR(?compound), "#"), "#"), REPLACE(STR(?compound), "[^/]*$", "")) AS ?namespace)
    BIND (IF(CONTAINS(STR(?object), "#"), STRAFTER(STR(?object), "#"), REPLACE(STR(?object), "^.*/", "")) AS ?objectName)
    BIND (IRI(CONCAT(?namespace, ?objectName, "_RestingPlacement", STR(?rank))) AS ?placement)
    BIND (IRI(CONCAT(STR(?placement), "_Transformation")) AS ?matrix)
    BIND (kbf:placementValue(?list, "stability", ?rank) AS ?stability)
    BIND (kbf:placementValue(?list, "tippingAngle", ?rank) AS ?tipping)
    BIND (kbf:placementValue(?list, "matrix", ?rank, 1) AS ?a11)
    BIND (kbf:placementValue(?list, "matrix", ?rank, 2) AS ?a12)
    BIND (kbf:placementValue(?list, "matrix", ?rank, 3) AS ?a13)
    BIND (kbf:placementValue(?list, "matrix", ?rank, 4) AS ?a14)
    BIND (kbf:placementValue(?list, "matrix", ?rank, 5) AS ?a21)
    BIND (kbf:placementValue(?list, "matrix", ?rank, 6) AS ?a22)
    BIND (kbf:placementValue(?list, "matrix", ?rank, 7) AS ?a23)
    BIND (kbf:placementValue(?list, "matrix", ?rank, 8) AS ?a24)
    BIND (kbf:placementValue(?list, "matrix", ?rank, 9) AS ?a31)
    BIND (kbf:placementValue(?list, "matrix", ?rank, 10) AS ?a32)
    BIND (kbf:placementValue(?list, "matrix", ?rank, 11) AS ?a33)
    BIND (kbf:placementValue(?list, "matrix", ?rank, 12) AS ?a34)
    BIND (kbf:placementValue(?list, "matrix", ?rank, 13) AS ?a41)
    BIND (kbf:placementValue(?list, "matrix", ?rank, 14) AS ?a42)
    BIND (kbf:placementValue(?list, "matrix", ?rank, 15) AS ?a43)
    BIND (kbf:placementValue(?list, "matrix", ?rank, 16) AS ?a44)
  }
  UNION
  {
    #@restrict ?object
    ?object smerobotics:shape ?compound .
    FILTER NOT EXISTS { ?chainNode swdl:succeedingLink|swdl:succeedingJoint ?object }
    BIND (kbf:restingPlacements(?object) AS ?list)
    VALUES ?rank { 1 2 3 4 5 6 7 8 9 10 11 12 }
    FILTER (?rank <= kbf:placementValue(?list, "count"))
    BIND (IF(CONTAINS(STR(?compound), "#"), CONCAT(STRBEFORE(STR(?compound), "#"), "#"), REPLACE(STR(?compound), "[^/]*$", "")) AS ?namespace)
    BIND (IF(CONTAINS(STR(?object), "#"), STRAFTER(STR(?object), "#"), REPLACE(STR(?object), "^.*/", "")) AS ?objectName)
    BIND (IRI(CONCAT(?namespace, ?objectName, "_RestingPlacement", STR(?rank))) AS ?placement)
    BIND (kbf:placementValue(?list, "supportFaceCount", ?rank) AS ?faceCount)
    VALUES ?d1 { 0 1 2 3 4 5 6 7 8 9 }
    FILTER (?d1 * 10 < ?faceCount)
    VALUES ?d0 { 0 1 2 3 4 5 6 7 8 9 }
    BIND (?d1 * 10 + ?d0 + 1 AS ?j)
    FILTER (?j <= ?faceCount)
    BIND (kbf:placementValue(?list, "supportFace", ?rank, ?j) AS ?face)
  }
}
