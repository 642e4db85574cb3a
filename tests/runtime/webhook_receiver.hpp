#pragma once
// A webhook receiver for tests: plain HTTP/1.1 on a real socket on 127.0.0.1, which checks each
// event's signature and time stamp as a site office's receiver would, and answers as scripted
// (a status, no answer, a slow trickle, a huge answer, a redirect). Its own threads (POSIX
// sockets), so a test may block while it answers. Shared by the runtime and CLI tests.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <QByteArray>
#include <QCryptographicHash>
#include <QMessageAuthenticationCode>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <ctime>
#include <deque>
#include <map>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace sitewalk::test {

class WebhookReceiver {
public:
    enum class Kind { Status, Hang, TrickleHeaders, Huge, Redirect };
    struct Answer {
        Kind kind = Kind::Status;
        int status = 200;
        std::string body = "ok";
        std::string location;  // for Redirect

        static Answer code(int code, std::string text = "ok") { return make(Kind::Status, code, std::move(text)); }
        static Answer hang() { return make(Kind::Hang, 0, ""); }
        static Answer trickle() { return make(Kind::TrickleHeaders, 200, ""); }
        static Answer huge(int code) { return make(Kind::Huge, code, ""); }
        static Answer redirect(std::string to) {
            Answer a = make(Kind::Redirect, 302, "");
            a.location = std::move(to);
            return a;
        }

    private:
        static Answer make(Kind kind, int code, std::string text) {
            Answer a;
            a.kind = kind;
            a.status = code;
            a.body = std::move(text);
            return a;
        }
    };
    struct Seen {
        std::string method, path, event, delivery, timestamp, signature, body;
        bool signature_ok = false;   // HMAC-SHA256(secret, "<timestamp>.<body>") matches
        bool fresh = false;          // the time stamp is within the tolerance of now
    };

    explicit WebhookReceiver(std::string secret, int tolerance_s = 300) : secret_(std::move(secret)), tolerance_s_(tolerance_s) {}
    ~WebhookReceiver() {
        close();
        stop_all_ = true;
        for (auto& t : handlers_) t.join();
    }

    // Listens on 127.0.0.1:`port` (0: a free one). False when it cannot.
    bool listen(int port = 0) {
        close();
        listen_fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
        const int one = 1;
        ::setsockopt(listen_fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
        sockaddr_in a{};
        a.sin_family = AF_INET;
        a.sin_port = htons(static_cast<uint16_t>(port));
        a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
        if (::bind(listen_fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 || ::listen(listen_fd_, 16) != 0) {
            ::close(listen_fd_);
            listen_fd_ = -1;
            return false;
        }
        socklen_t len = sizeof a;
        ::getsockname(listen_fd_, reinterpret_cast<sockaddr*>(&a), &len);
        port_ = ntohs(a.sin_port);
        stop_accept_ = false;
        acceptor_ = std::thread([this] { acceptLoop(); });
        return true;
    }
    // Stops listening (a receiver that is down); connections under way end too.
    void close() {
        if (listen_fd_ < 0) return;
        stop_accept_ = true;
        acceptor_.join();
        ::close(listen_fd_);
        listen_fd_ = -1;
    }
    // A port nothing listens on (bound and released).
    static int freePort() {
        WebhookReceiver r("");
        r.listen();
        const int p = r.port();
        r.close();
        return p;
    }

    int port() const { return port_; }
    std::string url(const std::string& path = "/hook") const {
        return "http://127.0.0.1:" + std::to_string(port_) + path;
    }
    // Answers, in order, to the requests to come; then `fallback`.
    void script(std::vector<Answer> answers, Answer fallback = Answer::code(200)) {
        std::lock_guard lock(mutex_);
        script_.assign(answers.begin(), answers.end());
        fallback_ = std::move(fallback);
    }
    std::vector<Seen> seen() const {
        std::lock_guard lock(mutex_);
        return seen_;
    }
    int count() const {
        std::lock_guard lock(mutex_);
        return static_cast<int>(seen_.size());
    }
    int connections() const { return connections_; }
    long long bytesSent() const { return bytes_sent_; }
    // How often each delivery id arrived.
    std::map<std::string, int> deliveries() const {
        std::map<std::string, int> n;
        for (const auto& s : seen()) ++n[s.delivery];
        return n;
    }

private:
    void acceptLoop() {
        while (!stop_accept_) {
            pollfd p{listen_fd_, POLLIN, 0};
            if (::poll(&p, 1, 50) <= 0) continue;
            const int fd = ::accept4(listen_fd_, nullptr, nullptr, SOCK_CLOEXEC);
            if (fd < 0) continue;
            ++connections_;
            std::lock_guard lock(mutex_);
            handlers_.emplace_back([this, fd] { handle(fd); });
        }
    }

    bool stopping() const { return stop_all_ || stop_accept_; }

    // Reads one request; false when the peer went away first.
    bool readRequest(int fd, std::string& head, std::string& body) {
        std::string data;
        char buf[4096];
        std::size_t header_end = std::string::npos, length = 0;
        while (!stopping()) {
            if (header_end != std::string::npos && data.size() >= header_end + 4 + length) break;
            pollfd p{fd, POLLIN, 0};
            if (::poll(&p, 1, 50) <= 0) continue;
            const ssize_t n = ::recv(fd, buf, sizeof buf, 0);
            if (n <= 0) return false;
            data.append(buf, static_cast<std::size_t>(n));
            if (header_end == std::string::npos && (header_end = data.find("\r\n\r\n")) != std::string::npos) {
                std::string lower = data.substr(0, header_end);
                std::transform(lower.begin(), lower.end(), lower.begin(), ::tolower);
                const auto at = lower.find("content-length:");
                if (at != std::string::npos) length = std::strtoul(lower.c_str() + at + 15, nullptr, 10);
            }
        }
        if (header_end == std::string::npos) return false;
        head = data.substr(0, header_end);
        body = data.substr(header_end + 4, length);
        return true;
    }

    static std::string header(const std::string& head, std::string name) {
        std::string lower = head;
        std::transform(lower.begin(), lower.end(), lower.begin(), ::tolower);
        std::transform(name.begin(), name.end(), name.begin(), ::tolower);
        const auto at = lower.find("\r\n" + name + ":");
        if (at == std::string::npos) return "";
        const auto start = head.find_first_not_of(' ', at + 3 + name.size());
        return head.substr(start, head.find("\r\n", start) - start);
    }

    bool sendAll(int fd, const std::string& data) {
        std::size_t off = 0;
        while (off < data.size() && !stopping()) {
            pollfd p{fd, POLLOUT, 0};
            if (::poll(&p, 1, 50) <= 0) continue;
            const ssize_t n = ::send(fd, data.data() + off, data.size() - off, MSG_NOSIGNAL);
            if (n <= 0) return false;
            off += static_cast<std::size_t>(n);
            bytes_sent_ += n;
        }
        return off == data.size();
    }

    void handle(int fd) {
        std::string head, body;
        if (readRequest(fd, head, body)) {
            Seen s;
            s.method = head.substr(0, head.find(' '));
            s.path = head.substr(s.method.size() + 1, head.find(' ', s.method.size() + 1) - s.method.size() - 1);
            s.event = header(head, "X-SiteWalk-Event");
            s.delivery = header(head, "X-SiteWalk-Delivery");
            s.timestamp = header(head, "X-SiteWalk-Timestamp");
            s.signature = header(head, "X-SiteWalk-Signature");
            s.body = body;
            // What a receiver does: recompute the signature over "<timestamp>.<body>" with the
            // shared secret, compare, and refuse a time stamp far from its own clock.
            const QByteArray expected =
                "sha256=" + QMessageAuthenticationCode::hash(QByteArray::fromStdString(s.timestamp + "." + body),
                                                             QByteArray::fromStdString(secret_), QCryptographicHash::Sha256)
                                .toHex();
            s.signature_ok = !s.signature.empty() && expected.toStdString() == s.signature;
            const long long ts = std::atoll(s.timestamp.c_str());
            s.fresh = ts > 0 && std::llabs(static_cast<long long>(std::time(nullptr)) - ts) <= tolerance_s_;
            Answer a;
            {
                std::lock_guard lock(mutex_);
                seen_.push_back(s);
                if (!script_.empty()) {
                    a = script_.front();
                    script_.pop_front();
                } else {
                    a = fallback_;
                }
            }
            answer(fd, a);
        }
        ::close(fd);
    }

    void answer(int fd, const Answer& a) {
        const auto status_line = [](int status) {
            return "HTTP/1.1 " + std::to_string(status) + (status < 300 ? " OK" : status < 400 ? " Found" : " Error") + "\r\n";
        };
        switch (a.kind) {
            case Kind::Status:
                sendAll(fd, status_line(a.status) + "Content-Type: text/plain\r\nContent-Length: " +
                                std::to_string(a.body.size()) + "\r\nConnection: close\r\n\r\n" + a.body);
                return;
            case Kind::Redirect:
                sendAll(fd, status_line(302) + "Location: " + a.location + "\r\nContent-Length: 0\r\nConnection: close\r\n\r\n");
                return;
            case Kind::Hang:
                while (!stopping()) std::this_thread::sleep_for(std::chrono::milliseconds(20));
                return;
            case Kind::TrickleHeaders: {
                const std::string all = status_line(200) + std::string(2000, 'X') + "\r\n\r\n";
                for (char c : all) {
                    if (stopping() || !sendAll(fd, std::string(1, c))) return;
                    std::this_thread::sleep_for(std::chrono::milliseconds(100));
                }
                return;
            }
            case Kind::Huge: {
                // Far more than any receiver should say: 200 MB, until the sender hangs up.
                if (!sendAll(fd, status_line(a.status) + "Content-Length: 200000000\r\nConnection: close\r\n\r\n")) return;
                const std::string chunk(64 * 1024, 'y');
                for (int i = 0; i < 200000000 / 65536 && !stopping(); ++i)
                    if (!sendAll(fd, chunk)) return;
                return;
            }
        }
    }

    std::string secret_;
    int tolerance_s_;
    int listen_fd_ = -1, port_ = 0;
    std::atomic<bool> stop_accept_{false}, stop_all_{false};
    std::atomic<int> connections_{0};
    std::atomic<long long> bytes_sent_{0};
    std::thread acceptor_;
    std::vector<std::thread> handlers_;
    mutable std::mutex mutex_;
    std::deque<Answer> script_;
    Answer fallback_;
    std::vector<Seen> seen_;
};

}  // namespace sitewalk::test
