#include "core/review/mcap_writer.hpp"

#include <algorithm>
#include <limits>
#include <zlib.h>

namespace sitewalk::core::review {
namespace {

constexpr char kMagic[] = {'\x89', 'M', 'C', 'A', 'P', '0', '\r', '\n'};

enum Op : std::uint8_t {
    kHeader = 0x01, kFooter = 0x02, kSchema = 0x03, kChannel = 0x04, kMessage = 0x05, kChunk = 0x06,
    kMessageIndex = 0x07, kChunkIndex = 0x08, kStatistics = 0x0B, kSummaryOffset = 0x0E, kDataEnd = 0x0F,
};

// Little-endian fields, the spec's only byte order.
void u8(std::string& s, std::uint8_t v) { s.push_back(static_cast<char>(v)); }
void u16(std::string& s, std::uint16_t v) {
    for (int i = 0; i < 2; ++i) s.push_back(static_cast<char>((v >> (8 * i)) & 0xFF));
}
void u32(std::string& s, std::uint32_t v) {
    for (int i = 0; i < 4; ++i) s.push_back(static_cast<char>((v >> (8 * i)) & 0xFF));
}
void u64(std::string& s, std::uint64_t v) {
    for (int i = 0; i < 8; ++i) s.push_back(static_cast<char>((v >> (8 * i)) & 0xFF));
}
std::uint32_t len32(std::size_t n) {
    if (n > std::numeric_limits<std::uint32_t>::max()) throw McapError("An MCAP field is larger than 4 GiB.");
    return static_cast<std::uint32_t>(n);
}
void str(std::string& s, std::string_view v) {
    u32(s, len32(v.size()));
    s.append(v);
}
// A record: opcode, content length, content.
void record(std::string& s, Op op, std::string_view content) {
    u8(s, op);
    u64(s, content.size());
    s.append(content);
}
std::uint32_t crc(std::string_view bytes, std::uint32_t seed = 0) {
    uLong c = seed == 0 ? crc32(0L, Z_NULL, 0) : seed;
    // zlib takes uInt lengths: feed large buffers in pieces.
    const auto* p = reinterpret_cast<const Bytef*>(bytes.data());
    std::size_t left = bytes.size();
    while (left > 0) {
        const uInt n = static_cast<uInt>(std::min<std::size_t>(left, 1u << 30));
        c = crc32(c, p, n);
        p += n;
        left -= n;
    }
    return static_cast<std::uint32_t>(c);
}

}  // namespace

McapWriter::McapWriter() : McapWriter(Options{}) {}

McapWriter::McapWriter(Options options) : options_(std::move(options)) {
    out_.append(kMagic, sizeof kMagic);
    std::string h;
    str(h, options_.profile);
    str(h, options_.library);
    record(out_, kHeader, h);
}

std::uint16_t McapWriter::addSchema(std::string_view name, std::string_view encoding, std::string_view data) {
    if (schemas_.size() >= 0xFFFE) throw McapError("An MCAP file holds at most 65534 schemas.");
    const auto id = static_cast<std::uint16_t>(schemas_.size() + 1);
    std::string c;
    u16(c, id);
    str(c, name);
    str(c, encoding);
    str(c, data);
    std::string r;
    record(r, kSchema, c);
    out_ += r;
    schemas_.push_back(std::move(r));
    return id;
}

std::uint16_t McapWriter::addChannel(std::uint16_t schema_id, std::string_view topic, std::string_view message_encoding,
                                     const std::map<std::string, std::string>& metadata) {
    if (schema_id > schemas_.size()) throw McapError("MCAP channel " + std::string(topic) + " names an unknown schema.");
    if (channels_.size() >= 0xFFFE) throw McapError("An MCAP file holds at most 65534 channels.");
    const auto id = static_cast<std::uint16_t>(channels_.size() + 1);
    std::string c;
    u16(c, id);
    u16(c, schema_id);
    str(c, topic);
    str(c, message_encoding);
    std::string m;
    for (const auto& [k, v] : metadata) {
        str(m, k);
        str(m, v);
    }
    str(c, m);
    std::string r;
    record(r, kChannel, c);
    out_ += r;
    channels_.push_back(std::move(r));
    channel_schema_.push_back(schema_id);
    return id;
}

void McapWriter::addMessage(std::uint16_t channel_id, std::uint64_t log_time, std::string_view data,
                            std::uint32_t sequence, std::optional<std::uint64_t> publish_time) {
    if (finished_) throw McapError("The MCAP file is finished already.");
    if (channel_id == 0 || channel_id > channels_.size()) throw McapError("An MCAP message names an unknown channel.");
    chunk_index_[channel_id].emplace_back(log_time, chunk_.size());
    std::string c;
    c.reserve(22 + data.size());
    u16(c, channel_id);
    u32(c, sequence);
    u64(c, log_time);
    u64(c, publish_time.value_or(log_time));
    c.append(data);
    record(chunk_, kMessage, c);
    if (chunk_messages_ == 0 || log_time < chunk_start_) chunk_start_ = log_time;
    if (chunk_messages_ == 0 || log_time > chunk_end_) chunk_end_ = log_time;
    ++chunk_messages_;
    if (message_count_ == 0 || log_time < start_) start_ = log_time;
    if (message_count_ == 0 || log_time > end_) end_ = log_time;
    ++message_count_;
    ++channel_counts_[channel_id];
    if (chunk_.size() >= options_.chunk_bytes || (options_.chunk_ns > 0 && chunk_end_ - chunk_start_ >= options_.chunk_ns))
        closeChunk();
}

void McapWriter::closeChunk() {
    flushChunk();
    drain();
}

void McapWriter::drain() {
    if (!options_.sink || out_.empty() || finished_) return;
    data_crc_ = crc(out_, data_crc_);
    options_.sink(out_);
    base_ += out_.size();
    out_.clear();
}

void McapWriter::flushChunk() {
    if (chunk_messages_ == 0) return;
    ChunkIndex ix;
    ix.start = chunk_start_;
    ix.end = chunk_end_;
    ix.offset = pos();
    ix.records_size = chunk_.size();
    std::string c;
    c.reserve(chunk_.size() + 64);
    u64(c, chunk_start_);
    u64(c, chunk_end_);
    u64(c, chunk_.size());
    u32(c, crc(chunk_));
    str(c, "");  // no compression
    u64(c, chunk_.size());
    c += chunk_;
    record(out_, kChunk, c);
    ix.length = pos() - ix.offset;
    const std::uint64_t index_start = pos();
    for (auto& [channel, entries] : chunk_index_) {
        // Readers binary-search an index by time: keep it sorted (stable, so equal times keep file order).
        std::stable_sort(entries.begin(), entries.end(),
                         [](const auto& a, const auto& b) { return a.first < b.first; });
        ix.index_offsets[channel] = pos();
        std::string m;
        u16(m, channel);
        u32(m, len32(entries.size() * 16));
        for (const auto& [t, off] : entries) {
            u64(m, t);
            u64(m, off);
        }
        record(out_, kMessageIndex, m);
    }
    ix.index_length = pos() - index_start;
    chunk_indexes_.push_back(std::move(ix));
    chunk_.clear();
    chunk_index_.clear();
    chunk_messages_ = 0;
}

std::string McapWriter::finish() {
    if (finished_) throw McapError("The MCAP file is finished already.");
    flushChunk();
    {
        std::string c;
        u32(c, crc(out_, data_crc_));
        record(out_, kDataEnd, c);
    }
    finished_ = true;
    const std::uint64_t summary_start = pos();
    struct Group {
        Op op;
        std::uint64_t start, length;
    };
    std::vector<Group> groups;
    auto group = [&](Op op, const auto& write) {
        const std::uint64_t start = pos();
        write();
        if (pos() > start) groups.push_back({op, start, pos() - start});
    };
    group(kSchema, [&] {
        for (const auto& r : schemas_) out_ += r;
    });
    group(kChannel, [&] {
        for (const auto& r : channels_) out_ += r;
    });
    group(kStatistics, [&] {
        std::string c;
        u64(c, message_count_);
        u16(c, static_cast<std::uint16_t>(schemas_.size()));
        u32(c, static_cast<std::uint32_t>(channels_.size()));
        u32(c, 0);  // attachments
        u32(c, 0);  // metadata
        u32(c, static_cast<std::uint32_t>(chunk_indexes_.size()));
        u64(c, start_);
        u64(c, end_);
        std::string counts;
        for (const auto& [channel, n] : channel_counts_) {
            u16(counts, channel);
            u64(counts, n);
        }
        str(c, counts);
        record(out_, kStatistics, c);
    });
    group(kChunkIndex, [&] {
        for (const ChunkIndex& ix : chunk_indexes_) {
            std::string c;
            u64(c, ix.start);
            u64(c, ix.end);
            u64(c, ix.offset);
            u64(c, ix.length);
            std::string offsets;
            for (const auto& [channel, off] : ix.index_offsets) {
                u16(offsets, channel);
                u64(offsets, off);
            }
            str(c, offsets);
            u64(c, ix.index_length);
            str(c, "");
            u64(c, ix.records_size);  // compressed size: the records are stored as they are
            u64(c, ix.records_size);
            record(out_, kChunkIndex, c);
        }
    });
    const std::uint64_t summary_offset_start = pos();
    for (const Group& g : groups) {
        std::string c;
        u8(c, g.op);
        u64(c, g.start);
        u64(c, g.length);
        record(out_, kSummaryOffset, c);
    }
    // The footer's CRC covers the summary, the offsets and the footer up to that CRC itself.
    u8(out_, kFooter);
    u64(out_, 20);
    u64(out_, summary_start);
    u64(out_, summary_offset_start);
    u32(out_, crc(std::string_view(out_).substr(summary_start - base_)));
    out_.append(kMagic, sizeof kMagic);
    if (options_.sink) {
        options_.sink(out_);
        base_ += out_.size();
        out_.clear();
        return {};
    }
    return std::move(out_);
}

}  // namespace sitewalk::core::review
