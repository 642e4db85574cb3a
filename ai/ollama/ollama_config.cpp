#include "ai/ollama/ollama_config.hpp"

#include <QHostAddress>

namespace sitewalk::ai::ollama {

static bool isLoopbackHost(const QString& host) {
    if (host.compare(QLatin1String("localhost"), Qt::CaseInsensitive) == 0) return true;
    QHostAddress address;
    if (!address.setAddress(host)) return false;
    return address.isLoopback();
}

std::optional<QString> endpointWarning(const QUrl& endpoint) {
    if (endpoint.scheme() != QLatin1String("http") || isLoopbackHost(endpoint.host()))
        return std::nullopt;
    return QStringLiteral("The Ollama endpoint %1 is another machine reached over plain HTTP: "
                          "camera frames and site descriptions will leave this machine "
                          "unencrypted. Use http://127.0.0.1:11434 or an HTTPS endpoint you trust.")
        .arg(endpoint.toString());
}

std::optional<QString> endpointProblem(const QUrl& endpoint) {
    if (!endpoint.isValid() || endpoint.host().isEmpty() ||
        (endpoint.scheme() != QLatin1String("http") && endpoint.scheme() != QLatin1String("https")))
        return QStringLiteral("'%1' is not an Ollama endpoint; give one like http://127.0.0.1:11434.")
            .arg(endpoint.toString());
    return std::nullopt;
}

}  // namespace sitewalk::ai::ollama
