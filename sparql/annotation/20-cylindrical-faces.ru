# Geometric conditions CylindricalFaceOutwards / CylindricalFaceInwards, parameter cad:radius.
# A cylinder's surface normal points radially away from its axis; the face's outward normal
# is that normal when cad:hasForwardOrientation is true (a shaft: Outwards) and its negation
# when false (a bore: Inwards).
#
# Condition IRIs follow docs/design.md: <face namespace> + class local name + "_" + face local name.
#
# One object: insert `VALUES ?object { <iri> }` at the `#@restrict ?object` line.
# Unchanged, every object is annotated. Idempotent (the same triples again add nothing).
PREFIX rdf: <http://www.w3.org/1999/02/22-rdf-syntax-ns#>
PREFIX cad: <http://kb.local/rest/kb/cad.owl#>
PREFIX grasp: <http://kb.local/rest/kb/bd-thesis-dev.owl#>
PREFIX smerobotics: <http://kb.local/rest/kb/smerobotics.owl#>

INSERT {
  ?condition rdf:type ?conditionClass ;
    cad:contains ?face ;
    cad:radius ?radius .
}
WHERE {
  #@restrict ?object
  ?object smerobotics:shape ?compound .
  ?compound cad:contains ?solid .
  ?solid cad:boundedBy ?shell .
  ?shell cad:contains ?face .
  ?face cad:representedBy ?surface .
  ?surface rdf:type cad:CylindricalSurface ; cad:radius ?radius .
  OPTIONAL { ?face cad:hasForwardOrientation ?forward }
  BIND (IF(COALESCE(?forward, true), grasp:CylindricalFaceOutwards, grasp:CylindricalFaceInwards) AS ?conditionClass)
  # docs/design.md's rule: in the face's namespace, never from local names alone
  BIND (IRI(CONCAT(IF(CONTAINS(STR(?face), "#"), CONCAT(STRBEFORE(STR(?face), "#"), "#"), REPLACE(STR(?face), "[^/]*$", "")), STRAFTER(STR(?conditionClass), "#"), "_", IF(CONTAINS(STR(?face), "#"), STRAFTER(STR(?face), "#"), REPLACE(STR(?face), "^.*/", "")))) AS ?condition)
}
