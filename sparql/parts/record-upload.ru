# Records where an upload's parts came from and when they were added, for the Part library
# (parts/list.rq): dcterms:source, the uploaded file's name as the operator chose it (for a STEP
# file the STEP file's, not the converted Turtle's), and dcterms:created, the store's clock
# (NOW(), an xsd:dateTime), on every object with an OntoBREP shape in the upload's graph and on
# every assembly there (a STEP file of several parts: its smerobotics:Assembly). The GUI runs it
# inside the upload's transaction, or on its temporary graph before parts/accept-upload.ru moves
# that graph, so the facts arrive in the same commit as the part and leave with it
# (parts/delete.ru). What the file itself says with these two properties about those subjects
# goes first: a part exported and uploaded again speaks of its earlier upload, not of this one.
# A client replaces EVERY `<urn:upload:the-upload>` with the upload's graph and fills EVERY
# `VALUES ?fileName { }` with the file name as a string literal; unchanged it does nothing.
PREFIX dcterms: <http://purl.org/dc/terms/>
PREFIX smerobotics: <http://kb.local/rest/kb/smerobotics.owl#>

DELETE { GRAPH <urn:upload:the-upload> { ?subject dcterms:source ?earlier } }
WHERE {
  VALUES ?fileName { }
  GRAPH <urn:upload:the-upload> {
    { ?subject smerobotics:shape ?compound } UNION { ?subject smerobotics:hasOccurrence ?occurrence }
    ?subject dcterms:source ?earlier .
  }
} ;

DELETE { GRAPH <urn:upload:the-upload> { ?subject dcterms:created ?earlier } }
WHERE {
  VALUES ?fileName { }
  GRAPH <urn:upload:the-upload> {
    { ?subject smerobotics:shape ?compound } UNION { ?subject smerobotics:hasOccurrence ?occurrence }
    ?subject dcterms:created ?earlier .
  }
} ;

INSERT { GRAPH <urn:upload:the-upload> { ?subject dcterms:source ?fileName ; dcterms:created ?now } }
WHERE {
  VALUES ?fileName { }
  GRAPH <urn:upload:the-upload> {
    { ?subject smerobotics:shape ?compound } UNION { ?subject smerobotics:hasOccurrence ?occurrence }
  }
  BIND (NOW() AS ?now)
}
