# Deletes a part with everything it owns: its grasp modes and poses, saved grasps, its geometric
# conditions, every node of its OntoBREP shape (compound, solids, shells, faces, wires, edges,
# vertices, points, surfaces, curves, directions, triangulations, triangles) with all their
# statements and the statements that point at them, the header of the file it came from, its placements in an
# assembly, and the object's own statements: afterwards nothing in the part's namespace remains
# (nothing at all once the last part of an imported assembly file is deleted).
# A client fills EVERY `VALUES ?object { }` block with the part's IRI; unchanged (empty
# VALUES) it deletes nothing.
PREFIX rdfs: <http://www.w3.org/2000/01/rdf-schema#>
PREFIX owl: <http://www.w3.org/2002/07/owl#>
PREFIX cad: <http://kb.local/rest/kb/cad.owl#>
PREFIX grasp: <http://kb.local/rest/kb/bd-thesis-dev.owl#>
PREFIX smerobotics: <http://kb.local/rest/kb/smerobotics.owl#>
PREFIX swdl: <http://kb.local/rest/kb/swdl.owl#>

# 0. its planning results (as planning/forget.ru: grasp modes with poses, link placements, matrices,
#    directions, score terms, arm configurations), the operator's saved grasps of it, its resting
#    placements and its pick location. Each UNION branch reads its nodes' statements itself: after
#    the UNION, RDF4J could join `?node ?p ?o` unbound, a scan of the whole store (see plan.ru's
#    operation 1)
DELETE { ?node ?p ?o }
WHERE {
  {
    VALUES ?object { }
    ?mode a grasp:GraspMode ; grasp:forObject ?object .
    ?mode (grasp:hasGraspPose|grasp:gripperPose|grasp:approachDirection|grasp:linkPlacement
           |grasp:transformation|grasp:scoreTerm|grasp:workcellPose|grasp:retreatDirection
           |grasp:robotConfiguration|grasp:preGraspConfiguration|grasp:liftConfiguration|swdl:jointValue)* ?node .
    ?node ?p ?o .
  }
  UNION
  {
    VALUES ?object { }
    ?node a grasp:SelectedGrasp ; grasp:forObject ?object .
    ?node ?p ?o .
  }
  UNION
  {
    # its resting placements (annotation/30-resting-placements.ru) and their matrices (two
    # branches: `grasp:transformation?` in a branch of its own matched nothing on RDF4J 5.2)
    VALUES ?object { }
    ?node grasp:placementOf ?object .
    ?node ?p ?o .
  }
  UNION
  {
    VALUES ?object { }
    ?placement grasp:placementOf ?object ;
      grasp:transformation ?node .
    ?node ?p ?o .
  }
  UNION
  {
    # where it stands on the table (parts/set-pick-location.ru)
    VALUES ?object { }
    ?object grasp:pickLocation ?node .
    ?node ?p ?o .
  }
} ;

# 1. the geometric conditions that contain its faces
DELETE { ?condition ?p ?o }
WHERE {
  VALUES ?object { }
  ?object smerobotics:shape ?compound .
  ?compound cad:contains ?solid .
  ?solid cad:boundedBy ?shell .
  ?shell cad:contains ?face .
  ?condition cad:contains ?face ; a ?conditionClass .
  ?conditionClass rdfs:subClassOf grasp:GeometricCondition .
  ?condition ?p ?o .
} ;

# 2. the header of the file its shape came from (`<namespace without #> a owl:Ontology`, e.g.
#    <http://kb.local/rest/kb/cad/bearing-ring.owl>), unless another object's shape still lives in
#    that namespace (the parts of one imported assembly share it)
DELETE { ?document ?p ?o }
WHERE {
  VALUES ?object { }
  ?object smerobotics:shape ?compound .
  BIND (IF(CONTAINS(STR(?compound), "#"), CONCAT(STRBEFORE(STR(?compound), "#"), "#"), REPLACE(STR(?compound), "[^/]*$", "")) AS ?namespace)
  BIND (IRI(SUBSTR(?namespace, 1, STRLEN(?namespace) - 1)) AS ?document)
  ?document a owl:Ontology ;
    ?p ?o .
  FILTER NOT EXISTS {
    ?other smerobotics:shape ?otherCompound .
    FILTER (?other != ?object && STRSTARTS(STR(?otherCompound), ?namespace))
  }
} ;

# 3. every node of its shape: the node's statements and the statements pointing at it
#    (one operation, so the shape is walked before anything of it is deleted)
DELETE { ?node ?p ?o . ?s ?q ?node }
WHERE {
  VALUES ?object { }
  ?object smerobotics:shape ?compound .
  ?compound (cad:contains|cad:boundedBy|cad:representedBy|cad:triangulatedBy|cad:position
             |cad:directionNormal|cad:directionX|cad:directionY|cad:directionZ|cad:direction
             |cad:firstNode|cad:secondNode|cad:thirdNode)* ?node .
  { ?node ?p ?o } UNION { ?s ?q ?node }
} ;

# 4. its placements in assemblies (a STEP import's smerobotics:PartOccurrence, each with its
#    swdl:transformation), and first an assembly that holds no other part, which would be left empty
DELETE { ?assembly ?p ?o }
WHERE {
  VALUES ?object { }
  ?assembly smerobotics:hasOccurrence/smerobotics:occurrenceOf ?object .
  FILTER NOT EXISTS {
    ?assembly smerobotics:hasOccurrence/smerobotics:occurrenceOf ?other .
    FILTER (?other != ?object)
  }
  ?assembly ?p ?o .
} ;
DELETE { ?occurrence ?p ?o . ?transformation ?tp ?to . ?assembly smerobotics:hasOccurrence ?occurrence }
WHERE {
  VALUES ?object { }
  ?occurrence smerobotics:occurrenceOf ?object ;
    ?p ?o .
  OPTIONAL { ?occurrence swdl:transformation ?transformation . ?transformation ?tp ?to }
  OPTIONAL { ?assembly smerobotics:hasOccurrence ?occurrence }
} ;

# 5. the object itself
DELETE { ?object ?p ?o }
WHERE {
  VALUES ?object { }
  ?object ?p ?o .
} ;
DELETE { ?s ?p ?object }
WHERE {
  VALUES ?object { }
  ?s ?p ?object .
}
