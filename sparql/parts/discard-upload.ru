# Drops an uploaded file's temporary named graph (a file that holds no OntoBREP part, see
# parts/uploaded-objects.rq): the store is left as it was before the upload.
# A client replaces `<urn:upload:the-upload>` with the graph's IRI; unchanged it does nothing
# (SILENT: that graph does not exist).
DROP SILENT GRAPH <urn:upload:the-upload>
