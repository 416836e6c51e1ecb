# Removes geometric conditions that must not stay, so that annotating never keeps stale ones:
#  1. conditions that contain a face which no longer belongs to any shell (its part was deleted
#     or replaced by other means than parts/delete.ru, which removes a part's conditions itself);
#  2. conditions of the annotated object(s) whose IRI is not the one docs/design.md's rule mints
#     (<namespace of the first face> + class local name + "_" + face local name ["-" + second
#     face local name]): conditions of an earlier version were named from local names alone
#     (grasp:CylindricalFaceOutwards_BearingRing_Face1), so two parts whose local names coincide
#     shared, and merged, one condition. The later files of the sequence mint them anew.
# Runs first in the annotation sequence (files NN-*.ru, in name order).
# Cheap on purpose, since it runs on every annotation: branch 1 starts from the five condition
# classes and asks one question per face (is it in a shell?); branch 2 rebuilds one IRI per
# condition of the object's faces (per pair of faces for the two-face classes). Only the
# conditions to remove are read in full.
# One object: a client may insert `VALUES ?object { <iri> }` at the `#@restrict ?object` line
# (branch 1 always looks at the whole store). Unchanged, every object is checked.
PREFIX cad: <http://kb.local/rest/kb/cad.owl#>
PREFIX grasp: <http://kb.local/rest/kb/bd-thesis-dev.owl#>
PREFIX smerobotics: <http://kb.local/rest/kb/smerobotics.owl#>

# The BINDs stay in the groups of the patterns they read (a BIND in a nested group of its own is
# evaluated on its own, over every condition in the store, before the join).
DELETE { ?condition ?property ?value }
WHERE {
  {
    # a sub-select, so that the conditions to remove are found first and only theirs are read
    SELECT DISTINCT ?condition
    WHERE {
      {
        VALUES ?conditionClass {
          grasp:TwoParallelPlanarFacesOutwards grasp:TwoParallelPlanarFacesInwards
          grasp:CylindricalFaceOutwards grasp:CylindricalFaceInwards grasp:PlanarFaceOutwards
        }
        ?condition a ?conditionClass ;
          cad:contains ?face .
        FILTER NOT EXISTS { ?shell cad:contains ?face }
      }
      UNION
      {
        #@restrict ?object
        ?object smerobotics:shape ?compound .
        ?compound cad:contains ?solid .
        ?solid cad:boundedBy ?shell .
        ?shell cad:contains ?face .
        ?condition cad:contains ?face ;
          a ?conditionClass .
        FILTER (?conditionClass IN (grasp:CylindricalFaceOutwards, grasp:CylindricalFaceInwards, grasp:PlanarFaceOutwards))
        BIND (IRI(CONCAT(IF(CONTAINS(STR(?face), "#"), CONCAT(STRBEFORE(STR(?face), "#"), "#"), REPLACE(STR(?face), "[^/]*$", "")),
            STRAFTER(STR(?conditionClass), "#"),
            "_", IF(CONTAINS(STR(?face), "#"), STRAFTER(STR(?face), "#"), REPLACE(STR(?face), "^.*/", "")))) AS ?minted)
        FILTER (?condition != ?minted)
      }
      UNION
      {
        # the object's two-face conditions first, in a sub-select of their own: joined freely,
        # `?condition cad:contains ?other` can be read before the class test, and the shell (which
        # contains the face as well) then yields all its faces squared (9 million rows for a
        # 3,000-face part, 10 s, seen when the ontologies moved into graphs of their own)
        {
          SELECT ?condition ?conditionClass ?face
          WHERE {
            #@restrict ?object
            ?object smerobotics:shape ?compound .
            ?compound cad:contains ?solid .
            ?solid cad:boundedBy ?shell .
            ?shell cad:contains ?face .
            ?condition cad:contains ?face ;
              a ?conditionClass .
            FILTER (?conditionClass IN (grasp:TwoParallelPlanarFacesOutwards, grasp:TwoParallelPlanarFacesInwards))
          }
        }
        ?condition cad:contains ?other .
        FILTER (STR(?face) < STR(?other))
        BIND (IRI(CONCAT(IF(CONTAINS(STR(?face), "#"), CONCAT(STRBEFORE(STR(?face), "#"), "#"), REPLACE(STR(?face), "[^/]*$", "")),
            STRAFTER(STR(?conditionClass), "#"),
            "_", IF(CONTAINS(STR(?face), "#"), STRAFTER(STR(?face), "#"), REPLACE(STR(?face), "^.*/", "")),
            "-", IF(CONTAINS(STR(?other), "#"), STRAFTER(STR(?other), "#"), REPLACE(STR(?other), "^.*/", "")))) AS ?minted)
        FILTER (?condition != ?minted)
      }
    }
  }
  ?condition ?property ?value .
}
