# Where a part stands on the table: fill EVERY `VALUES (?object ?x ?y ?turn) { }` block
# with rows `(<object> x y turn)`: the part's resting frame (the table under its centre of mass)
# moved to (x, y) mm in the table's frame and turned by `turn` degrees about the table's +z. It
# replaces the part's grasp:pickLocation (absent: the workcell's default, in front of the robot).
# The arm's reach depends on it: a real change (another position or turn than the one the planner
# took so far) drops the object's planned grasp modes with their poses in the same request, as
# set-material.ru does, so robot programs never read a plan made for the old location; plan again
# (planning/plan.ru). The matrix lives in the namespace of the object's shape, as its resting
# placements do: deleting the part deletes it. Unchanged (empty VALUES) it changes nothing.
PREFIX cad: <http://kb.local/rest/kb/cad.owl#>
PREFIX grasp: <http://kb.local/rest/kb/bd-thesis-dev.owl#>
PREFIX swdl: <http://kb.local/rest/kb/swdl.owl#>
PREFIX smerobotics: <http://kb.local/rest/kb/smerobotics.owl#>
PREFIX xsd: <http://www.w3.org/2001/XMLSchema#>
PREFIX math: <http://www.w3.org/2005/xpath-functions/math#>
PREFIX ofn: <http://www.ontotext.com/sparql/functions/>

# 1. the object's plans, when the location the planner took so far (its own, else the workcell's
#    default, else the table's origin) really changes
DELETE { ?node ?p ?o }
WHERE {
  VALUES (?object ?x ?y ?turn) { }
  ?object smerobotics:shape ?compound .
  OPTIONAL { ?object grasp:pickLocation ?own . ?own cad:a14 ?ownX ; cad:a24 ?ownY ; cad:a11 ?ownCos ; cad:a21 ?ownSin }
  OPTIONAL {
    ?workcell a swdl:Workcell ; grasp:pickLocation ?default .
    ?default cad:a14 ?defaultX ; cad:a24 ?defaultY ; cad:a11 ?defaultCos ; cad:a21 ?defaultSin
  }
  BIND (COALESCE(?ownX, ?defaultX, 0) AS ?oldX)
  BIND (COALESCE(?ownY, ?defaultY, 0) AS ?oldY)
  BIND (math:atan2(COALESCE(?ownSin, ?defaultSin, 0), COALESCE(?ownCos, ?defaultCos, 1)) AS ?oldTurn)
  BIND (ofn:toRadians(?turn) - ?oldTurn AS ?turned)
  FILTER (ABS(?oldX - ?x) > 1e-6 || ABS(?oldY - ?y) > 1e-6 || ABS(math:atan2(math:sin(?turned), math:cos(?turned))) > 1e-9)
  ?mode a grasp:GraspMode ; grasp:forObject ?object .
  ?mode (grasp:hasGraspPose|grasp:gripperPose|grasp:approachDirection|grasp:linkPlacement
         |grasp:transformation|grasp:scoreTerm|grasp:workcellPose|grasp:retreatDirection
         |grasp:robotConfiguration|grasp:preGraspConfiguration|grasp:liftConfiguration|swdl:jointValue)* ?node .
  ?node ?p ?o .
} ;

# 2. its previous pick location
DELETE { ?object grasp:pickLocation ?previous . ?previous ?q ?v }
WHERE {
  VALUES (?object ?x ?y ?turn) { }
  ?object smerobotics:shape ?compound ; grasp:pickLocation ?previous .
  ?previous ?q ?v .
} ;

# 3. the new one
INSERT {
  ?object grasp:pickLocation ?matrix .
  ?matrix a cad:TransformationMatrix ;
    cad:a11 ?c ; cad:a12 ?minusS ; cad:a13 0.0e0 ; cad:a14 ?xd ;
    cad:a21 ?s ; cad:a22 ?c ; cad:a23 0.0e0 ; cad:a24 ?yd ;
    cad:a31 0.0e0 ; cad:a32 0.0e0 ; cad:a33 1.0e0 ; cad:a34 0.0e0 ;
    cad:a41 0.0e0 ; cad:a42 0.0e0 ; cad:a43 0.0e0 ; cad:a44 1.0e0 .
}
WHERE {
  VALUES (?object ?x ?y ?turn) { }
  ?object smerobotics:shape ?compound .
  BIND (IF(CONTAINS(STR(?compound), "#"), CONCAT(STRBEFORE(STR(?compound), "#"), "#"), REPLACE(STR(?compound), "[^/]*$", "")) AS ?namespace)
  BIND (IF(CONTAINS(STR(?object), "#"), STRAFTER(STR(?object), "#"), REPLACE(STR(?object), "^.*/", "")) AS ?objectName)
  BIND (IRI(CONCAT(?namespace, ?objectName, "_PickLocation")) AS ?matrix)
  BIND (ofn:toRadians(?turn) AS ?radians)
  BIND (xsd:double(math:cos(?radians)) AS ?c)
  BIND (xsd:double(math:sin(?radians)) AS ?s)
  BIND (-?s AS ?minusS)
  BIND (xsd:double(?x) AS ?xd)
  BIND (xsd:double(?y) AS ?yd)
}
