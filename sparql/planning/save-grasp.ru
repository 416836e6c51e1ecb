# Saves the operator's choice of a grasp: one grasp:SelectedGrasp per object and gripper,
# pointing at a stored pose (grasp:selectedPose); saving again replaces the earlier choice.
# A client fills BOTH `VALUES (?object ?gripper ?pose) { }` blocks with one row
# `(<object> <gripper> <pose>)`; the pose must be a pose of a mode of that object and gripper
# (else nothing is saved). Unchanged (empty VALUES) it changes nothing. To clear the choice
# without saving another, use clear-grasp.ru.
# The IRI is deterministic: grasp:SelectedGrasp_ + MD5 of "<object> <gripper>".
PREFIX grasp: <http://kb.local/rest/kb/bd-thesis-dev.owl#>

DELETE { ?old ?p ?o }
WHERE {
  VALUES (?object ?gripper ?pose) { }
  ?mode grasp:forObject ?object ;
    grasp:forGripper ?gripper ;
    grasp:hasGraspPose ?pose .
  ?old a grasp:SelectedGrasp ;
    grasp:forObject ?object ;
    grasp:forGripper ?gripper ;
    ?p ?o .
} ;

INSERT {
  ?selection a grasp:SelectedGrasp ;
    grasp:forObject ?object ;
    grasp:forGripper ?gripper ;
    grasp:selectedPose ?pose .
}
WHERE {
  VALUES (?object ?gripper ?pose) { }
  ?mode grasp:forObject ?object ;
    grasp:forGripper ?gripper ;
    grasp:hasGraspPose ?pose .
  BIND (IRI(CONCAT(STR(grasp:), "SelectedGrasp_", MD5(CONCAT(STR(?object), " ", STR(?gripper))))) AS ?selection)
}
