#include "core/review/zip_writer.hpp"

#include <zlib.h>

#include <algorithm>
#include <ctime>
#include <limits>

namespace sitewalk::core::review {

namespace {

void put16(std::string& out, std::uint32_t v) {
    out += static_cast<char>(v & 0xFF);
    out += static_cast<char>((v >> 8) & 0xFF);
}
void put32(std::string& out, std::uint32_t v) {
    put16(out, v & 0xFFFF);
    put16(out, v >> 16);
}

constexpr std::uint64_t kMax32 = std::numeric_limits<std::uint32_t>::max();

// Raw deflate (no zlib header), as ZIP method 8 wants.
std::string deflateRaw(std::string_view bytes) {
    z_stream z{};
    if (deflateInit2(&z, Z_BEST_COMPRESSION, Z_DEFLATED, -15, 8, Z_DEFAULT_STRATEGY) != Z_OK)
        throw ZipError("The archive could not be compressed (zlib would not start).");
    std::string out(deflateBound(&z, static_cast<uLong>(bytes.size())), '\0');
    z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(bytes.data()));
    z.avail_in = static_cast<uInt>(bytes.size());
    z.next_out = reinterpret_cast<Bytef*>(out.data());
    z.avail_out = static_cast<uInt>(out.size());
    const int rc = deflate(&z, Z_FINISH);
    out.resize(z.total_out);
    deflateEnd(&z);
    if (rc != Z_STREAM_END) throw ZipError("The archive could not be compressed (zlib failed).");
    return out;
}

}  // namespace

bool safeZipEntryName(std::string_view name) {
    if (name.empty() || name.size() > 1024 || name.front() == '/') return false;
    std::string_view rest = name;
    if (rest.back() == '/') rest.remove_suffix(1);
    if (rest.empty()) return false;
    for (char c : name)
        if (static_cast<unsigned char>(c) < 0x20 || c == 0x7F || c == '\\' || c == ':') return false;
    std::size_t start = 0;
    while (start <= rest.size()) {
        const std::size_t slash = rest.find('/', start);
        const std::string_view part = rest.substr(start, slash == std::string_view::npos ? std::string_view::npos : slash - start);
        if (part.empty() || part == "." || part == "..") return false;
        if (slash == std::string_view::npos) break;
        start = slash + 1;
    }
    return true;
}

ZipWriter::ZipWriter(Timestamp stamp) {
    std::time_t t = static_cast<std::time_t>(stamp.ns / 1'000'000'000);
    std::tm tm{};
    gmtime_r(&t, &tm);
    const int year = std::max(tm.tm_year + 1900, 1980);  // DOS dates start in 1980
    dos_date_ = static_cast<std::uint16_t>((year - 1980) << 9 | (tm.tm_mon + 1) << 5 | tm.tm_mday);
    dos_time_ = static_cast<std::uint16_t>(tm.tm_hour << 11 | tm.tm_min << 5 | tm.tm_sec / 2);
}

void ZipWriter::addFolder(std::string_view name) {
    std::string folder(name);
    if (folder.empty() || folder.back() != '/') folder += '/';
    add(folder, {}, false, true);
}

void ZipWriter::addFile(std::string_view name, std::string_view bytes, bool compress) {
    if (!name.empty() && name.back() == '/') throw ZipError("A file entry's name cannot end in '/'.");
    add(name, bytes, compress, false);
}

void ZipWriter::add(std::string_view name, std::string_view bytes, bool compress, bool folder) {
    if (!safeZipEntryName(name)) throw ZipError("Refused an archive entry named '" + std::string(name) + "'.");
    for (const auto& e : entries_)
        if (e.name == name) throw ZipError("The archive already has an entry named '" + std::string(name) + "'.");
    if (bytes.size() > kMax32 || entries_.size() >= 0xFFFF)
        throw ZipError("The archive would be larger than a ZIP file without ZIP64 can hold.");
    Entry e;
    e.name = std::string(name);
    e.folder = folder;
    e.size = static_cast<std::uint32_t>(bytes.size());
    e.crc = static_cast<std::uint32_t>(
        crc32(crc32(0L, Z_NULL, 0), reinterpret_cast<const Bytef*>(bytes.data()), static_cast<uInt>(bytes.size())));
    std::string deflated;
    std::string_view data = bytes;
    if (compress && !bytes.empty()) {
        deflated = deflateRaw(bytes);
        if (deflated.size() < bytes.size()) {
            data = deflated;
            e.method = 8;
        }
    }
    e.compressed = static_cast<std::uint32_t>(data.size());
    if (out_.size() + 30 + name.size() + data.size() > kMax32)
        throw ZipError("The archive would be larger than 4 GB, more than a ZIP file without ZIP64 can hold.");
    e.offset = static_cast<std::uint32_t>(out_.size());

    put32(out_, 0x04034b50);                       // local file header
    put16(out_, folder ? 10 : 20);                 // version needed: 1.0 for a folder, 2.0 for deflate
    put16(out_, 0x0800);                           // names are UTF-8
    put16(out_, e.method);
    put16(out_, dos_time_);
    put16(out_, dos_date_);
    put32(out_, e.crc);
    put32(out_, e.compressed);
    put32(out_, e.size);
    put16(out_, static_cast<std::uint32_t>(name.size()));
    put16(out_, 0);                                // no extra field
    out_ += name;
    out_ += data;
    entries_.push_back(std::move(e));
}

std::string ZipWriter::finish() {
    const std::uint64_t directory_start = out_.size();
    for (const auto& e : entries_) {
        put32(out_, 0x02014b50);                   // central directory header
        put16(out_, 3 << 8 | 20);                  // made by: Unix, APPNOTE 2.0
        put16(out_, e.folder ? 10 : 20);
        put16(out_, 0x0800);
        put16(out_, e.method);
        put16(out_, dos_time_);
        put16(out_, dos_date_);
        put32(out_, e.crc);
        put32(out_, e.compressed);
        put32(out_, e.size);
        put16(out_, static_cast<std::uint32_t>(e.name.size()));
        put16(out_, 0);                            // extra field
        put16(out_, 0);                            // comment
        put16(out_, 0);                            // disk number
        put16(out_, 0);                            // internal attributes
        // External attributes: Unix mode in the high half (rwxr-xr-x folder, rw-r--r-- file),
        // and the MS-DOS folder bit.
        put32(out_, e.folder ? (0040755u << 16 | 0x10) : (0100644u << 16));
        put32(out_, e.offset);
        out_ += e.name;
    }
    const std::uint64_t directory_size = out_.size() - directory_start;
    if (out_.size() + 22 > kMax32)
        throw ZipError("The archive would be larger than 4 GB, more than a ZIP file without ZIP64 can hold.");
    put32(out_, 0x06054b50);                       // end of central directory
    put16(out_, 0);
    put16(out_, 0);
    put16(out_, static_cast<std::uint32_t>(entries_.size()));
    put16(out_, static_cast<std::uint32_t>(entries_.size()));
    put32(out_, static_cast<std::uint32_t>(directory_size));
    put32(out_, static_cast<std::uint32_t>(directory_start));
    put16(out_, 0);                                // no archive comment
    entries_.clear();
    return std::move(out_);
}

}  // namespace sitewalk::core::review
