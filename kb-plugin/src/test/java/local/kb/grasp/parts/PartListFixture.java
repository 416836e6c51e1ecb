package local.kb.grasp.parts;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.util.List;

import local.kb.grasp.sparql.SparqlFiles;

/**
 * An upload as the Part library sends it, for the tests of parts/record-upload.ru and parts/list.rq:
 * a file with an assembly "Fixture" that places a base once and a pin twice (two copies of the demo
 * cube's shape under other names), the base still saying it came from an earlier upload, as a part
 * exported and uploaded again does; and the updates the GUI runs on the upload's graph.
 */
public final class PartListFixture {
    public static final String NS = "http://example.org/fixture.owl#";
    public static final String BASE = NS + "Base";
    public static final String PIN = NS + "Pin";
    public static final String ASSEMBLY = NS + "Fixture";
    /** what the operator uploaded: the STEP file's name, not the converted Turtle's */
    public static final String FILE_NAME = "fixture \"v2\".step";

    private PartListFixture() {
    }

    /** The file as Turtle. */
    public static String turtle(SparqlFiles files) {
        String cube;
        try {
            cube = Files.readString(files.root().resolveSibling("ontologies").resolve("parts").resolve("cube-block.ttl"));
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
        StringBuilder t = new StringBuilder();
        for (String name : List.of("Base", "Pin")) {
            t.append(cube.replace("http://kb.local/rest/kb/cad/cube-block.owl", "http://example.org/fixture-" + name.toLowerCase() + ".owl")
                    .replace("grasp:CubeBlock ", "<" + NS + name + "> ")
                    .replaceFirst("(smerobotics:Part ;\\s+rdfs:label )\"[^\"]*\"", "$1\"" + name + "\"")).append('\n');
        }
        t.append("""
                @prefix dcterms: <http://purl.org/dc/terms/> .
                @prefix rdfs: <http://www.w3.org/2000/01/rdf-schema#> .
                @prefix smerobotics: <http://kb.local/rest/kb/smerobotics.owl#> .
                <%1$sFixture> a smerobotics:Assembly ; rdfs:label "Fixture" ;
                  smerobotics:hasOccurrence <%1$sOccurrence1>, <%1$sOccurrence2>, <%1$sOccurrence3> .
                <%1$sOccurrence1> a smerobotics:PartOccurrence ; smerobotics:occurrenceOf <%1$sBase> .
                <%1$sOccurrence2> a smerobotics:PartOccurrence ; smerobotics:occurrenceOf <%1$sPin> .
                <%1$sOccurrence3> a smerobotics:PartOccurrence ; smerobotics:occurrenceOf <%1$sPin> .
                <%1$sBase> dcterms:source "an earlier export.ttl" ; dcterms:created "2020-01-01T00:00:00Z"^^<http://www.w3.org/2001/XMLSchema#dateTime> .
                """.formatted(NS));
        return t.toString();
    }

    /** parts/record-upload.ru for the upload's graph and file name. */
    public static String recordUpload(SparqlFiles files, String graph, String fileName) {
        String text = SparqlFiles.replaceIri(files.read("parts/record-upload.ru"), "urn:upload:the-upload", graph);
        return SparqlFiles.fillValues(text, "?fileName", List.of('"' + fileName.replace("\\", "\\\\").replace("\"", "\\\"") + '"'));
    }

    /** parts/accept-upload.ru for the upload's graph (a store without REST transactions). */
    public static String acceptUpload(SparqlFiles files, String graph) {
        return SparqlFiles.replaceIri(files.read("parts/accept-upload.ru"), "urn:upload:the-upload", graph);
    }
}
