# For a store without REST transactions (the GUI's upload otherwise commits a transaction, see
# parts/uploaded-objects.rq): moves an uploaded file from its temporary named graph into the
# default graph, in one request (one transaction): ADD copies the graph's statements
# store-side, DROP empties it (about three times faster than INSERT … WHERE + DELETE … WHERE,
# which evaluate a pattern over the whole file twice: 1.3 s against 4.3 s for 100,000 statements).
# A client replaces EVERY `<urn:upload:the-upload>` with the graph's IRI (ADD and DROP take an
# IRI, not a variable); unchanged it does nothing (SILENT: that graph does not exist).
ADD SILENT <urn:upload:the-upload> TO DEFAULT ;
DROP SILENT GRAPH <urn:upload:the-upload>
