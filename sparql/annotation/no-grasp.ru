# Sets or clears the noGrasp flag of faces ("this face must not be touched").
# Not part of the annotation sequence (that is the NN-*.ru files): a client fills BOTH
# VALUES blocks with the same rows, one per face it decides on: `(<face> true)` to flag
# it, `(<face> false)` to clear it. Unchanged (empty VALUES) it changes nothing.
# Conditions are kept for flagged faces; matching rejects them (docs/design.md).
# A real change of a face's flag makes the planned grasp modes of its object stale: the
# first operation also drops them (with their poses), so robot programs never read a plan
# made with the old flags; plan again (planning/plan.ru).
PREFIX cad: <http://kb.local/rest/kb/cad.owl#>
PREFIX grasp: <http://kb.local/rest/kb/bd-thesis-dev.owl#>
PREFIX swdl: <http://kb.local/rest/kb/swdl.owl#>
PREFIX smerobotics: <http://kb.local/rest/kb/smerobotics.owl#>

DELETE { ?face cad:noGrasp ?previous . ?node ?p ?o }
WHERE {
  VALUES (?face ?noGrasp) { }
  OPTIONAL { ?face cad:noGrasp ?previous }
  OPTIONAL {
    # the planning results of the face's object, when the face's flag really changes
    ?shell cad:contains ?face .
    ?solid cad:boundedBy ?shell .
    ?compound cad:contains ?solid .
    ?object smerobotics:shape ?compound .
    ?mode a grasp:GraspMode ; grasp:forObject ?object .
    ?mode (grasp:hasGraspPose|grasp:gripperPose|grasp:approachDirection|grasp:linkPlacement
           |grasp:transformation|grasp:scoreTerm|grasp:workcellPose|grasp:retreatDirection
           |grasp:robotConfiguration|grasp:preGraspConfiguration|grasp:liftConfiguration|swdl:jointValue)* ?node .
    ?node ?p ?o .
    FILTER (EXISTS { ?face cad:noGrasp true } != ?noGrasp)
  }
} ;

INSERT { ?face cad:noGrasp true }
WHERE {
  VALUES (?face ?noGrasp) { }
  ?face a cad:Face .
  FILTER (?noGrasp)
}
