package local.kb.grasp.server;

import com.sun.net.httpserver.HttpExchange;
import org.eclipse.rdf4j.model.Model;
import org.eclipse.rdf4j.model.impl.TreeModel;
import org.eclipse.rdf4j.model.impl.SimpleValueFactory;
import org.eclipse.rdf4j.repository.config.RepositoryConfig;
import org.eclipse.rdf4j.repository.sail.config.SailRepositoryConfig;
import org.eclipse.rdf4j.rio.RDFWriter;
import org.eclipse.rdf4j.sail.lmdb.config.LmdbStoreConfig;

import java.io.ByteArrayOutputStream;
import java.io.IOException;

/**
 * {@code GET /repositories/kb/config}: the repository's configuration in RDF4J's configuration vocabulary
 * (an LMDB store without an inferencer; {@code deploy/kb-repository.ttl} creates a NativeStore on a stock
 * RDF4J Server, whose LMDB store of 5.0.3 fails there, see that file). The embedded server has one fixed repository, so the configuration cannot be changed.
 */
final class RepositoryConfigHandler {
    void handle(HttpExchange ex) throws IOException {
        String m = ex.getRequestMethod();
        if (!m.equals("GET") && !m.equals("HEAD")) {
            throw new ApiException(405, "the configuration of the embedded repository '" + StoreConfig.REPOSITORY_ID
                    + "' is fixed (LMDB store, no inference); it cannot be changed over HTTP");
        }
        var offer = ContentNegotiation.chooseOr406(ex.getRequestHeaders().getFirst("Accept"), Formats.RDF);
        ByteArrayOutputStream buf = new ByteArrayOutputStream();
        RDFWriter writer = Formats.writer(offer.value(), buf);
        Model model = model(Exchanges.requestUrl(ex));
        writer.startRDF();
        model.getNamespaces().forEach(n -> writer.handleNamespace(n.getPrefix(), n.getName()));
        model.forEach(writer::handleStatement);
        writer.endRDF();
        Exchanges.send(ex, 200, Formats.contentType(offer.value(), offer.contentType()), buf.toByteArray());
    }

    static Model model(String requestUrl) {
        LmdbStoreConfig store = new LmdbStoreConfig(KnowledgeBaseStore.TRIPLE_INDEXES);
        store.setForceSync(true);
        RepositoryConfig config = new RepositoryConfig(StoreConfig.REPOSITORY_ID,
                "Grasp planning knowledge base (LMDB store)", new SailRepositoryConfig(store));
        Model model = new TreeModel();
        String repo = requestUrl.replaceAll("/config$", "");
        config.export(model, SimpleValueFactory.getInstance().createIRI(repo + "#" + StoreConfig.REPOSITORY_ID));
        model.setNamespace("config", "tag:rdf4j.org,2023:config/");
        model.setNamespace("rdfs", "http://www.w3.org/2000/01/rdf-schema#");
        return model;
    }
}
