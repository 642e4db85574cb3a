#pragma once
// Writes a ZIP archive in memory (PKWARE APPNOTE 6.3: local headers, the central directory,
// no ZIP64, no encryption), for the exports that are archives (the BCF .bcfzip). Entries are
// deflated (zlib) or stored; names are checked so that an archive never holds a path that
// leaves the folder it is unpacked into. Every entry gets the same time stamp, so the same
// content gives the same bytes. One writer per archive, any thread.
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "core/types/time.hpp"

namespace sitewalk::core::review {

class ZipError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// True when `name` is a relative path of plain parts ("a/b.png", "a/"): not empty, no leading
// "/", no "\", no ".." or "." part, no empty part, no drive ("C:"), no control characters.
bool safeZipEntryName(std::string_view name);

class ZipWriter {
public:
    // `stamp`: wall-clock time written into every entry (as UTC, to the two seconds DOS time has).
    explicit ZipWriter(Timestamp stamp);

    // A folder entry ("name/"); archivers and BCF readers want one for each folder.
    void addFolder(std::string_view name);
    // A file; `compress` deflates it (off for data that is compressed already, such as PNG).
    void addFile(std::string_view name, std::string_view bytes, bool compress = true);
    // The archive. Throws ZipError past 4 GiB or 65535 entries (no ZIP64).
    std::string finish();

private:
    struct Entry {
        std::string name;
        std::uint32_t crc = 0, compressed = 0, size = 0, offset = 0;
        std::uint16_t method = 0;
        bool folder = false;
    };
    void add(std::string_view name, std::string_view bytes, bool compress, bool folder);

    std::string out_;
    std::vector<Entry> entries_;
    std::uint16_t dos_time_ = 0, dos_date_ = 0;
};

}  // namespace sitewalk::core::review
