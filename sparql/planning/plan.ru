# Plans grasp modes and poses and stores them (docs/design.md "Grasp modes and poses"): for each
# object and gripper, every match of a capability of the gripper with a geometric condition of
# the object becomes a grasp:GraspMode (valid or not, with reasons); each valid mode gets its
# collision-checked, scored poses from the plugin (kbf:graspPlan), executable or not (with the
# reason); the modes are ranked per object and gripper.
#
# A client inserts `VALUES (?object ?gripper) { (<object> <gripper>) }` at EVERY
# `#@restrict (?object ?gripper)` line; unchanged it plans every object with every gripper.
# Planning again replaces that pair's earlier result (operation 1). Results of objects that lost
# their shape are dropped on every run; annotation/no-grasp.ru drops an object's results when
# its noGrasp faces change (see sparql/README.md, "Stale plans").
#
# The part rests on the table in its chosen placement (grasp:chosenPlacement), else in its most
# stable one (grasp:stabilityRank 1, from annotation/30-resting-placements.ru), else as drawn (+z up,
# its lowest point on the table); each mode says which (grasp:forPlacement, absent as drawn).
# Planner settings (constants in operation 5): the ideal approach direction (0, 0, -1), i.e.
# from above, in the table's frame, and the approach distance 40 mm. A client may change both
# numbers in the text. The gripper's forces and limits are in its ontology (sparql/README.md).
# The arm: the workcell's robot (of the first workcell by IRI; the one whose chain carries the
# gripper, else the first, which takes the gripper from its station) must reach each pose (grasp, pre-grasp, a 100 mm lift) with the part at its pick
# location (grasp:pickLocation of the object, else of the workcell); each pose stores
# grasp:isReachable, the arm's joint values at the three stages (grasp:robotConfiguration,
# grasp:preGraspConfiguration, grasp:liftConfiguration), the gripper in the workcell's frame
# (grasp:workcellPose) and the lift (grasp:retreatDirection, grasp:retreatDistance). The value of
# the arm's n-th joint (from the base) in a configuration <c> is the node <c>_J<n>: grasps.rq reads
# the joint values by these IRIs (a chain walk per pose is slow on the LMDB store).
#
# Why in rows of index VALUES: a SPARQL function returns one value, and a stock RDF4J Server
# evaluates no property functions; so kbf:graspPlan packs a mode's poses into one string and
# kbf:planValue reads it field by field, one row per pose (?k), per matrix (?m) and per term (?t).
PREFIX rdf: <http://www.w3.org/1999/02/22-rdf-syntax-ns#>
PREFIX rdfs: <http://www.w3.org/2000/01/rdf-schema#>
PREFIX owl: <http://www.w3.org/2002/07/owl#>
PREFIX cad: <http://kb.local/rest/kb/cad.owl#>
PREFIX grasp: <http://kb.local/rest/kb/bd-thesis-dev.owl#>
PREFIX smerobotics: <http://kb.local/rest/kb/smerobotics.owl#>
PREFIX swdl: <http://kb.local/rest/kb/swdl.owl#>
PREFIX kbf: <http://kb.local/rest/kb/functions#>

# 1. forget the earlier results of the planned pairs, and every result whose object has no
#    shape any more (the part was deleted); a saved grasp (grasp:SelectedGrasp) stays: pose
#    IRIs are deterministic, so it points at the same pose again once that is planned again.
#    Each UNION branch walks from its own modes: with the walk after the UNION, RDF4J could join
#    it unbound, from every node of the store (210 s against 2 s for a 40-sided prism's results
#    in a store that held another part's plan, docs/benchmarks.md "plan.ru operation by operation")
DELETE { ?node ?p ?o }
WHERE {
  {
    #@restrict (?object ?gripper)
    ?mode a grasp:GraspMode ; grasp:forObject ?object ; grasp:forGripper ?gripper .
    ?mode (grasp:hasGraspPose|grasp:gripperPose|grasp:approachDirection|grasp:linkPlacement
           |grasp:transformation|grasp:scoreTerm|grasp:workcellPose|grasp:retreatDirection
           |grasp:robotConfiguration|grasp:preGraspConfiguration|grasp:liftConfiguration|swdl:jointValue)* ?node .
    ?node ?p ?o .
  }
  UNION
  {
    # the modes of the parts gone first (MINUS: the shaped parts once), then the walk from them alone;
    # not a sub-select with FILTER NOT EXISTS, on which RDF4J 5.2.0's LMDB store failed the whole
    # update with "Invalid argument" (docs/upgrading-rdf4j.md, section 3)
    { ?mode a grasp:GraspMode ; grasp:forObject ?gone . MINUS { ?gone smerobotics:shape ?anyShape } }
    ?mode (grasp:hasGraspPose|grasp:gripperPose|grasp:approachDirection|grasp:linkPlacement
           |grasp:transformation|grasp:scoreTerm|grasp:workcellPose|grasp:retreatDirection
           |grasp:robotConfiguration|grasp:preGraspConfiguration|grasp:liftConfiguration|swdl:jointValue)* ?node .
    ?node ?p ?o .
  }
} ;

# 2. the modes: every match (capability of ?gripper × condition of ?object of the class the
#    capability requires); valid when no face is noGrasp and every value check passes (a
#    missing value fails). IRI: in the namespace of the condition's first face (by IRI string),
#    from the condition's and the capability's local names and a hash of the capability IRI, so
#    parts or grippers whose local names coincide never share a mode.
INSERT {
  ?mode a grasp:GraspMode ;
    grasp:forObject ?object ;
    grasp:forGripper ?gripper ;
    grasp:usesCapability ?capability ;
    grasp:usesCondition ?condition ;
    grasp:isValid ?valid ;
    grasp:isExecutable ?notExecutable ;
    grasp:forPlacement ?restingPlacement .
}
WHERE {
  #@restrict (?object ?gripper)
  ?gripper grasp:hasGraspingCapability ?capability .
  ?capability a ?capabilityClass .
  ?capabilityClass rdfs:subClassOf ?requirement .
  ?requirement owl:onProperty grasp:requiresGeometricCondition ;
    owl:onClass ?conditionClass .
  FILTER (isIRI(?capabilityClass))
  ?object smerobotics:shape ?compound .
  FILTER NOT EXISTS { ?chainNode swdl:succeedingLink|swdl:succeedingJoint ?object }
  ?compound cad:contains ?solid .
  ?solid cad:boundedBy ?shell .
  ?shell cad:contains ?firstFace .
  ?condition cad:contains ?firstFace ;
    a ?conditionClass .
  FILTER NOT EXISTS {
    ?condition cad:contains ?otherFace .
    FILTER (STR(?otherFace) < STR(?firstFace))
  }
  BIND (EXISTS { ?condition cad:contains ?noGraspFace . ?noGraspFace cad:noGrasp true } AS ?touchesNoGrasp)
  BIND (EXISTS {
    ?capability grasp:needsValueChecking ?check .
    ?check grasp:valueToCheckProperty ?propertyText ;
      grasp:rangeMin ?min ;
      grasp:rangeMax ?max .
    FILTER NOT EXISTS {
      ?condition ?checkedProperty ?value .
      FILTER (STR(?checkedProperty) = STR(?propertyText) && ?value >= ?min && ?value <= ?max)
    }
  } AS ?checkFails)
  BIND (!?touchesNoGrasp && !?checkFails AS ?valid)
  BIND (IF(?valid, ?unbound, false) AS ?notExecutable)
  BIND (STR(?firstFace) AS ?faceText)
  BIND (IF(CONTAINS(?faceText, "#"), CONCAT(STRBEFORE(?faceText, "#"), "#"), REPLACE(?faceText, "[^/]*$", "")) AS ?namespace)
  BIND (IF(CONTAINS(STR(?condition), "#"), STRAFTER(STR(?condition), "#"), REPLACE(STR(?condition), "^.*/", "")) AS ?conditionName)
  BIND (IF(CONTAINS(STR(?capability), "#"), STRAFTER(STR(?capability), "#"), REPLACE(STR(?capability), "^.*/", "")) AS ?capabilityName)
  BIND (IRI(CONCAT(?namespace, "GraspMode_", ?conditionName, "_", ?capabilityName, "_",
                   SUBSTR(MD5(STR(?capability)), 1, 8))) AS ?mode)
  OPTIONAL { ?object grasp:chosenPlacement ?chosen . ?chosen grasp:placementOf ?object }
  OPTIONAL { ?mostStable grasp:placementOf ?object ; grasp:stabilityRank 1 }
  BIND (COALESCE(?chosen, ?mostStable) AS ?restingPlacement)
} ;

# 3. why an invalid mode is invalid: its noGrasp faces and its failed value checks. Each UNION
#    branch matches the mode itself: with the mode outside the UNION, RDF4J evaluated the value
#    checks' OPTIONAL without the mode's condition bound, a scan of every statement per check
#    (6.7 s against 0.1 s for the 200 invalid modes of a 400-sided prism, docs/benchmarks.md)
INSERT { ?mode grasp:reason ?reason }
WHERE {
  {
    #@restrict (?object ?gripper)
    ?mode a grasp:GraspMode ;
      grasp:forObject ?object ;
      grasp:forGripper ?gripper ;
      grasp:isValid false ;
      grasp:usesCapability ?capability ;
      grasp:usesCondition ?condition .
    ?condition cad:contains ?face .
    ?face cad:noGrasp true .
    BIND (CONCAT("face ", STR(?face), " is noGrasp") AS ?reason)
  }
  UNION
  {
    #@restrict (?object ?gripper)
    ?mode a grasp:GraspMode ;
      grasp:forObject ?object ;
      grasp:forGripper ?gripper ;
      grasp:isValid false ;
      grasp:usesCapability ?capability ;
      grasp:usesCondition ?condition .
    ?capability grasp:needsValueChecking ?check .
    ?check grasp:valueToCheckProperty ?propertyText ;
      grasp:rangeMin ?min ;
      grasp:rangeMax ?max .
    BIND (IRI(STR(?propertyText)) AS ?property)
    OPTIONAL { ?condition ?property ?value }
    FILTER (!COALESCE(?value >= ?min && ?value <= ?max, false))
    BIND (CONCAT("[", STR(?min), ", ", STR(?max), "]") AS ?range)
    BIND (IF(BOUND(?value),
             CONCAT(STR(?check), ": ", STR(?property), " = ", STR(?value), " is outside ", ?range),
             CONCAT(STR(?check), ": ", STR(?property), " is missing (range ", ?range, ")")) AS ?reason)
  }
} ;

# 4. the feasibility score of a valid mode (thesis 5.1.2.4): the mean over the capability's
#    value checks that name grasp:RelativeDifferenceToMeanFeasibilityCheck of
#    1 - |value - mean| / mean, mean = (min + max) / 2 (that method's rule string, inlined:
#    an update cannot run a query text stored in the store)
INSERT { ?mode grasp:feasibilityScore ?score }
WHERE {
  {
    SELECT ?mode (AVG(?checkScore) AS ?score)
    WHERE {
      #@restrict (?object ?gripper)
      ?mode a grasp:GraspMode ;
        grasp:forObject ?object ;
        grasp:forGripper ?gripper ;
        grasp:isValid true ;
        grasp:usesCapability ?capability ;
        grasp:usesCondition ?condition .
      ?capability grasp:needsValueChecking ?check .
      ?check grasp:valueCheckFeasibilityScoreMethod ?method ;
        grasp:valueToCheckProperty ?propertyText ;
        grasp:rangeMin ?min ;
        grasp:rangeMax ?max .
      FILTER (STR(?method) = STR(grasp:RelativeDifferenceToMeanFeasibilityCheck))
      BIND (IRI(STR(?propertyText)) AS ?property)
      ?condition ?property ?value .
      BIND ((?min + ?max) / 2 AS ?mean)
      BIND (1 - ABS(?value - ?mean) / ?mean AS ?checkScore)
    }
    GROUP BY ?mode
  }
} ;

# 5. the poses of the valid modes, from the plugin's plan of each mode (kbf:graspPlan, computed
#    once per mode and evaluation, read with kbf:planValue): the mode's executability and reason;
#    per pose (?k = its rank, from the digits ?d2 ?d1 ?d0: up to 999 poses a mode) its own
#    triples; per pose and matrix ?m (0: the gripper pose, i: the placement of link i) the
#    matrix; per pose and score term ?t the term. One UNION branch per kind of row, each with
#    only the BINDs it needs.
INSERT {
  ?mode grasp:isExecutable ?executable ;
    grasp:reason ?modeReason ;
    grasp:hasGraspPose ?pose .
  ?pose a grasp:GraspPose ;
    grasp:poseRank ?k ;
    grasp:poseScore ?poseScore ;
    grasp:isCollisionFree ?collisionFree ;
    grasp:holdsWeight ?holdsWeight ;
    grasp:jawOpening ?jawOpening ;
    grasp:preGraspJawOpening ?preGraspJawOpening ;
    grasp:approachDistance ?approachDistance ;
    grasp:approachDirection ?approach ;
    grasp:collidingLink ?collidingLink ;
    grasp:reason ?poseReason ;
    grasp:isReachable ?reachable ;
    grasp:retreatDirection ?retreat ;
    grasp:retreatDistance ?retreatDistance ;
    grasp:gripperPose ?gripperPose ;
    grasp:workcellPose ?workcellPose ;
    grasp:linkPlacement ?placement ;
    grasp:scoreTerm ?term ;
    ?stageProperty ?configuration .
  ?approach a cad:Direction ; cad:x ?ax ; cad:y ?ay ; cad:z ?az .
  ?retreat a cad:Direction ; cad:x ?rx ; cad:y ?ry ; cad:z ?rz .
  ?configuration a swdl:JointConfiguration ; swdl:jointValue ?jointValue .
  ?jointValue swdl:joint ?joint ; rdf:value ?radians .
  ?term a grasp:ScoreTerm ; rdfs:label ?termLabel ; rdf:value ?termValue .
  ?placement a grasp:LinkPlacement ; grasp:link ?link ; grasp:transformation ?matrix .
  ?matrix a cad:TransformationMatrix ;
    cad:a11 ?a11 ; cad:a12 ?a12 ; cad:a13 ?a13 ; cad:a14 ?a14 ;
    cad:a21 ?a21 ; cad:a22 ?a22 ; cad:a23 ?a23 ; cad:a24 ?a24 ;
    cad:a31 ?a31 ; cad:a32 ?a32 ; cad:a33 ?a33 ; cad:a34 ?a34 ;
    cad:a41 0.0e0 ; cad:a42 0.0e0 ; cad:a43 0.0e0 ; cad:a44 1.0e0 .
}
WHERE {
  {
    #@restrict (?object ?gripper)
    ?mode a grasp:GraspMode ;
      grasp:forObject ?object ;
      grasp:forGripper ?gripper ;
      grasp:isValid true ;
      grasp:usesCapability ?capability ;
      grasp:usesCondition ?condition .
    OPTIONAL { ?mode grasp:forPlacement ?restingPlacement }
    OPTIONAL { { SELECT (MIN(?aWorkcell) AS ?workcell) WHERE { ?aWorkcell a swdl:Workcell } } }
    BIND (kbf:graspPlan(?object, ?gripper, ?capability, ?condition, 0.0, 0.0, -1.0, 40.0, COALESCE(?restingPlacement, "as drawn"), COALESCE(?workcell, "no workcell")) AS ?plan)
    BIND (kbf:planValue(?plan, "executable") AS ?executable)
    BIND (kbf:planValue(?plan, "reason") AS ?modeReason)
  }
  UNION
  {
    #@restrict (?object ?gripper)
    ?mode a grasp:GraspMode ;
      grasp:forObject ?object ;
      grasp:forGripper ?gripper ;
      grasp:isValid true ;
      grasp:usesCapability ?capability ;
      grasp:usesCondition ?condition .
    OPTIONAL { ?mode grasp:forPlacement ?restingPlacement }
    OPTIONAL { { SELECT (MIN(?aWorkcell) AS ?workcell) WHERE { ?aWorkcell a swdl:Workcell } } }
    BIND (kbf:graspPlan(?object, ?gripper, ?capability, ?condition, 0.0, 0.0, -1.0, 40.0, COALESCE(?restingPlacement, "as drawn"), COALESCE(?workcell, "no workcell")) AS ?plan)
    BIND (COALESCE(kbf:planValue(?plan, "poseCount"), 0) AS ?poseCount)
    VALUES ?d2 { 0 1 2 3 4 5 6 7 8 9 }
    FILTER (?d2 * 100 < ?poseCount)
    VALUES ?d1 { 0 1 2 3 4 5 6 7 8 9 }
    FILTER (?d2 * 100 + ?d1 * 10 < ?poseCount)
    VALUES ?d0 { 0 1 2 3 4 5 6 7 8 9 }
    BIND (?d2 * 100 + ?d1 * 10 + ?d0 + 1 AS ?k)
    FILTER (?k <= ?poseCount)
    BIND (IRI(CONCAT(STR(?mode), "_", kbf:planValue(?plan, "id", ?k))) AS ?pose)
    BIND (kbf:planValue(?plan, "score", ?k) AS ?poseScore)
    BIND (kbf:planValue(?plan, "collisionFree", ?k) AS ?collisionFree)
    BIND (kbf:planValue(?plan, "holdsWeight", ?k) AS ?holdsWeight)
    BIND (kbf:planValue(?plan, "jawOpening", ?k) AS ?jawOpening)
    BIND (kbf:planValue(?plan, "preGraspJawOpening", ?k) AS ?preGraspJawOpening)
    BIND (kbf:planValue(?plan, "approachDistance", ?k) AS ?approachDistance)
    BIND (kbf:planValue(?plan, "collidingLink", ?k) AS ?collidingLink)
    BIND (kbf:planValue(?plan, "poseReason", ?k) AS ?poseReason)
    BIND (IRI(CONCAT(STR(?pose), "_Approach")) AS ?approach)
    BIND (kbf:planValue(?plan, "approachX", ?k) AS ?ax)
    BIND (kbf:planValue(?plan, "approachY", ?k) AS ?ay)
    BIND (kbf:planValue(?plan, "approachZ", ?k) AS ?az)
    BIND (kbf:planValue(?plan, "reachable", ?k) AS ?reachable)
    BIND (IRI(CONCAT(STR(?pose), "_Retreat")) AS ?retreat)
    BIND (kbf:planValue(?plan, "retreatX") AS ?rx)
    BIND (kbf:planValue(?plan, "retreatY") AS ?ry)
    BIND (kbf:planValue(?plan, "retreatZ") AS ?rz)
    BIND (kbf:planValue(?plan, "retreatDistance") AS ?retreatDistance)
  }
  UNION
  {
    #@restrict (?object ?gripper)
    ?mode a grasp:GraspMode ;
      grasp:forObject ?object ;
      grasp:forGripper ?gripper ;
      grasp:isValid true ;
      grasp:usesCapability ?capability ;
      grasp:usesCondition ?condition .
    OPTIONAL { ?mode grasp:forPlacement ?restingPlacement }
    OPTIONAL { { SELECT (MIN(?aWorkcell) AS ?workcell) WHERE { ?aWorkcell a swdl:Workcell } } }
    BIND (kbf:graspPlan(?object, ?gripper, ?capability, ?condition, 0.0, 0.0, -1.0, 40.0, COALESCE(?restingPlacement, "as drawn"), COALESCE(?workcell, "no workcell")) AS ?plan)
    BIND (COALESCE(kbf:planValue(?plan, "poseCount"), 0) AS ?poseCount)
    VALUES ?d2 { 0 1 2 3 4 5 6 7 8 9 }
    FILTER (?d2 * 100 < ?poseCount)
    VALUES ?d1 { 0 1 2 3 4 5 6 7 8 9 }
    FILTER (?d2 * 100 + ?d1 * 10 < ?poseCount)
    VALUES ?d0 { 0 1 2 3 4 5 6 7 8 9 }
    BIND (?d2 * 100 + ?d1 * 10 + ?d0 + 1 AS ?k)
    FILTER (?k <= ?poseCount)
    BIND (IRI(CONCAT(STR(?mode), "_", kbf:planValue(?plan, "id", ?k))) AS ?pose)
    VALUES ?m { -1 0 1 2 3 4 5 6 7 8 9 }
    FILTER (?m <= kbf:planValue(?plan, "linkCount"))
    BIND (kbf:planValue(?plan, "workcellPose", ?k, 1) AS ?inWorkcell)
    FILTER (?m >= 0 || BOUND(?inWorkcell))
    BIND (IF(?m = 0, IRI(CONCAT(STR(?pose), "_GripperPose")), ?unbound) AS ?gripperPose)
    BIND (IF(?m = -1, IRI(CONCAT(STR(?pose), "_WorkcellPose")), ?unbound) AS ?workcellPose)
    BIND (IF(?m > 0, IRI(CONCAT(STR(?pose), "_Link", STR(?m))), ?unbound) AS ?placement)
    BIND (IF(?m > 0, kbf:planValue(?plan, "link", ?m), ?unbound) AS ?link)
    BIND (IF(?m = 0, ?gripperPose, IF(?m = -1, ?workcellPose, IRI(CONCAT(STR(?placement), "_Transformation")))) AS ?matrix)
    BIND (IF(?m = 0, kbf:planValue(?plan, "gripperPose", ?k, 1), IF(?m = -1, kbf:planValue(?plan, "workcellPose", ?k, 1), kbf:planValue(?plan, "linkPlacement", ?k, ?m, 1))) AS ?a11)
    BIND (IF(?m = 0, kbf:planValue(?plan, "gripperPose", ?k, 2), IF(?m = -1, kbf:planValue(?plan, "workcellPose", ?k, 2), kbf:planValue(?plan, "linkPlacement", ?k, ?m, 2))) AS ?a12)
    BIND (IF(?m = 0, kbf:planValue(?plan, "gripperPose", ?k, 3), IF(?m = -1, kbf:planValue(?plan, "workcellPose", ?k, 3), kbf:planValue(?plan, "linkPlacement", ?k, ?m, 3))) AS ?a13)
    BIND (IF(?m = 0, kbf:planValue(?plan, "gripperPose", ?k, 4), IF(?m = -1, kbf:planValue(?plan, "workcellPose", ?k, 4), kbf:planValue(?plan, "linkPlacement", ?k, ?m, 4))) AS ?a14)
    BIND (IF(?m = 0, kbf:planValue(?plan, "gripperPose", ?k, 5), IF(?m = -1, kbf:planValue(?plan, "workcellPose", ?k, 5), kbf:planValue(?plan, "linkPlacement", ?k, ?m, 5))) AS ?a21)
    BIND (IF(?m = 0, kbf:planValue(?plan, "gripperPose", ?k, 6), IF(?m = -1, kbf:planValue(?plan, "workcellPose", ?k, 6), kbf:planValue(?plan, "linkPlacement", ?k, ?m, 6))) AS ?a22)
    BIND (IF(?m = 0, kbf:planValue(?plan, "gripperPose", ?k, 7), IF(?m = -1, kbf:planValue(?plan, "workcellPose", ?k, 7), kbf:planValue(?plan, "linkPlacement", ?k, ?m, 7))) AS ?a23)
    BIND (IF(?m = 0, kbf:planValue(?plan, "gripperPose", ?k, 8), IF(?m = -1, kbf:planValue(?plan, "workcellPose", ?k, 8), kbf:planValue(?plan, "linkPlacement", ?k, ?m, 8))) AS ?a24)
    BIND (IF(?m = 0, kbf:planValue(?plan, "gripperPose", ?k, 9), IF(?m = -1, kbf:planValue(?plan, "workcellPose", ?k, 9), kbf:planValue(?plan, "linkPlacement", ?k, ?m, 9))) AS ?a31)
    BIND (IF(?m = 0, kbf:planValue(?plan, "gripperPose", ?k, 10), IF(?m = -1, kbf:planValue(?plan, "workcellPose", ?k, 10), kbf:planValue(?plan, "linkPlacement", ?k, ?m, 10))) AS ?a32)
    BIND (IF(?m = 0, kbf:planValue(?plan, "gripperPose", ?k, 11), IF(?m = -1, kbf:planValue(?plan, "workcellPose", ?k, 11), kbf:planValue(?plan, "linkPlacement", ?k, ?m, 11))) AS ?a33)
    BIND (IF(?m = 0, kbf:planValue(?plan, "gripperPose", ?k, 12), IF(?m = -1, kbf:planValue(?plan, "workcellPose", ?k, 12), kbf:planValue(?plan, "linkPlacement", ?k, ?m, 12))) AS ?a34)
  }
  UNION
  {
    #@restrict (?object ?gripper)
    ?mode a grasp:GraspMode ;
      grasp:forObject ?object ;
      grasp:forGripper ?gripper ;
      grasp:isValid true ;
      grasp:usesCapability ?capability ;
      grasp:usesCondition ?condition .
    OPTIONAL { ?mode grasp:forPlacement ?restingPlacement }
    OPTIONAL { { SELECT (MIN(?aWorkcell) AS ?workcell) WHERE { ?aWorkcell a swdl:Workcell } } }
    BIND (kbf:graspPlan(?object, ?gripper, ?capability, ?condition, 0.0, 0.0, -1.0, 40.0, COALESCE(?restingPlacement, "as drawn"), COALESCE(?workcell, "no workcell")) AS ?plan)
    BIND (COALESCE(kbf:planValue(?plan, "poseCount"), 0) AS ?poseCount)
    VALUES ?d2 { 0 1 2 3 4 5 6 7 8 9 }
    FILTER (?d2 * 100 < ?poseCount)
    VALUES ?d1 { 0 1 2 3 4 5 6 7 8 9 }
    FILTER (?d2 * 100 + ?d1 * 10 < ?poseCount)
    VALUES ?d0 { 0 1 2 3 4 5 6 7 8 9 }
    BIND (?d2 * 100 + ?d1 * 10 + ?d0 + 1 AS ?k)
    FILTER (?k <= ?poseCount)
    BIND (IRI(CONCAT(STR(?mode), "_", kbf:planValue(?plan, "id", ?k))) AS ?pose)
    VALUES ?t { 1 2 3 4 5 6 7 8 9 }
    BIND (kbf:planValue(?plan, "termLabel", ?k, ?t) AS ?termLabel)
    FILTER (BOUND(?termLabel))
    BIND (kbf:planValue(?plan, "termValue", ?k, ?t) AS ?termValue)
    BIND (IRI(CONCAT(STR(?pose), "_Term_", ?termLabel)) AS ?term)
  }
  UNION
  {
    #@restrict (?object ?gripper)
    ?mode a grasp:GraspMode ;
      grasp:forObject ?object ;
      grasp:forGripper ?gripper ;
      grasp:isValid true ;
      grasp:usesCapability ?capability ;
      grasp:usesCondition ?condition .
    OPTIONAL { ?mode grasp:forPlacement ?restingPlacement }
    OPTIONAL { { SELECT (MIN(?aWorkcell) AS ?workcell) WHERE { ?aWorkcell a swdl:Workcell } } }
    BIND (kbf:graspPlan(?object, ?gripper, ?capability, ?condition, 0.0, 0.0, -1.0, 40.0, COALESCE(?restingPlacement, "as drawn"), COALESCE(?workcell, "no workcell")) AS ?plan)
    BIND (COALESCE(kbf:planValue(?plan, "jointCount"), 0) AS ?jointCount)
    FILTER (?jointCount > 0)
    BIND (COALESCE(kbf:planValue(?plan, "poseCount"), 0) AS ?poseCount)
    VALUES ?d2 { 0 1 2 3 4 5 6 7 8 9 }
    FILTER (?d2 * 100 < ?poseCount)
    VALUES ?d1 { 0 1 2 3 4 5 6 7 8 9 }
    FILTER (?d2 * 100 + ?d1 * 10 < ?poseCount)
    VALUES ?d0 { 0 1 2 3 4 5 6 7 8 9 }
    BIND (?d2 * 100 + ?d1 * 10 + ?d0 + 1 AS ?k)
    FILTER (?k <= ?poseCount)
    BIND (IRI(CONCAT(STR(?mode), "_", kbf:planValue(?plan, "id", ?k))) AS ?pose)
    VALUES (?s ?stageProperty ?stageName) {
      (1 grasp:robotConfiguration "Grasp") (2 grasp:preGraspConfiguration "PreGrasp") (3 grasp:liftConfiguration "Lift")
    }
    VALUES ?j { 1 2 3 4 5 6 7 8 9 }
    FILTER (?j <= ?jointCount)
    BIND (kbf:planValue(?plan, "configuration", ?k, ?s, ?j) AS ?radians)
    FILTER (BOUND(?radians))
    BIND (IRI(CONCAT(STR(?pose), "_", ?stageName, "Configuration")) AS ?configuration)
    BIND (IRI(CONCAT(STR(?configuration), "_J", STR(?j))) AS ?jointValue)
    BIND (kbf:planValue(?plan, "joint", ?j) AS ?joint)
  }
} ;

# 6. the ranks of the valid modes: 1 + the number of valid modes of the same object and
#    gripper before them (executable first, then the higher feasibility score, then the higher
#    score of the best collision-free pose, then the IRI). Every pair of valid modes is one row,
#    the mode itself included (it is never before itself); ?before is the other mode when it
#    comes first. (Pairs of valid modes only: a faceted part has thousands of invalid ones.)
INSERT { ?mode grasp:modeRank ?rank }
WHERE {
  {
    SELECT ?mode (COUNT(DISTINCT ?before) + 1 AS ?rank)
    WHERE {
      #@restrict (?object ?gripper)
      ?mode a grasp:GraspMode ;
        grasp:forObject ?object ;
        grasp:forGripper ?gripper ;
        grasp:isValid true .
      OPTIONAL { ?mode grasp:isExecutable ?executable }
      OPTIONAL { ?mode grasp:feasibilityScore ?score }
      OPTIONAL {
        ?mode grasp:hasGraspPose ?firstPose .
        ?firstPose grasp:poseRank 1 ; grasp:isCollisionFree true ; grasp:poseScore ?best .
      }
      ?other a grasp:GraspMode ;
        grasp:forObject ?object ;
        grasp:forGripper ?gripper ;
        grasp:isValid true .
      OPTIONAL { ?other grasp:isExecutable ?otherExecutable }
      OPTIONAL { ?other grasp:feasibilityScore ?otherScore }
      OPTIONAL {
        ?other grasp:hasGraspPose ?otherFirstPose .
        ?otherFirstPose grasp:poseRank 1 ; grasp:isCollisionFree true ; grasp:poseScore ?otherBest .
      }
      BIND (IF(COALESCE(?executable, false), 1, 0) AS ?e)
      BIND (COALESCE(?score, -1) AS ?s)
      # pose scores to 1e-6: engines round the planner's sums differently in the last digits
      BIND (COALESCE(ROUND(?best * 1000000), -1) AS ?b)
      BIND (IF(COALESCE(?otherExecutable, false), 1, 0) AS ?oe)
      BIND (COALESCE(?otherScore, -1) AS ?os)
      BIND (COALESCE(ROUND(?otherBest * 1000000), -1) AS ?ob)
      BIND (IF(?oe > ?e || (?oe = ?e && (?os > ?s || (?os = ?s
               && (?ob > ?b || (?ob = ?b && STR(?other) < STR(?mode)))))), ?other, ?unbound) AS ?before)
    }
    GROUP BY ?mode
  }
} ;

# 7. the invalid modes share the rank after the last valid one: 1 + the number of valid modes of
#    their object and gripper, counted once per pair (counted per invalid mode, as an OPTIONAL of
#    each, it took 2.5 s for the 200 invalid modes of a 400-sided prism)
INSERT { ?mode grasp:modeRank ?rank }
WHERE {
  #@restrict (?object ?gripper)
  ?mode a grasp:GraspMode ;
    grasp:forObject ?object ;
    grasp:forGripper ?gripper ;
    grasp:isValid false .
  OPTIONAL {
    SELECT ?object ?gripper (COUNT(DISTINCT ?valid) AS ?validCount)
    WHERE {
      #@restrict (?object ?gripper)
      ?valid a grasp:GraspMode ;
        grasp:forObject ?object ;
        grasp:forGripper ?gripper ;
        grasp:isValid true .
    }
    GROUP BY ?object ?gripper
  }
  BIND (COALESCE(?validCount, 0) + 1 AS ?rank)
}
