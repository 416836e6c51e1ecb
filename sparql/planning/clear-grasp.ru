# Clears the operator's saved grasp of objects with grippers. A client fills the
# `VALUES (?object ?gripper) { }` block with rows `(<object> <gripper>)`; unchanged it changes nothing.
PREFIX grasp: <http://kb.local/rest/kb/bd-thesis-dev.owl#>

DELETE { ?selection ?p ?o }
WHERE {
  VALUES (?object ?gripper) { }
  ?selection a grasp:SelectedGrasp ;
    grasp:forObject ?object ;
    grasp:forGripper ?gripper ;
    ?p ?o .
}
