#pragma once
// Writes an MCAP file in memory (https://mcap.dev/spec, major version 0): the magic, the
// Header, Schema and Channel records in the data section, Messages gathered into uncompressed
// Chunks each followed by its Message Index records, Data End with the data section's CRC,
// then a summary (Schemas, Channels, Statistics, Chunk Indexes) grouped by opcode, Summary
// Offsets and the Footer with the summary's CRC. Readers use the summary to seek to a time.
// With a sink the bytes leave as they are made (a live recording, core/review/mcap_recording.hpp):
// the header, schemas and channels on drain(), each chunk and its indexes once it is closed,
// the summary on finish(); a file cut short then still holds every chunk closed before.
// One writer per file, one thread at a time.
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace sitewalk::core::review {

class McapError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

class McapWriter {
public:
    struct Options {
        std::string profile;                 // "" (no well-known profile: the JSON channels say theirs)
        std::string library = "SiteWalk";    // who wrote the file, for debugging
        std::size_t chunk_bytes = 1u << 20;  // a chunk is closed once its records pass this size
        // A chunk is also closed once its messages span this much log time (0: by size only),
        // so a live recording loses at most that much when the process dies.
        std::uint64_t chunk_ns = 0;
        // Where the bytes go as they are made; empty: kept until finish() returns them.
        // It throws (McapError) when it cannot write.
        std::function<void(std::string_view)> sink;
    };
    McapWriter();
    explicit McapWriter(Options options);

    // Ids start at 1. A schema must be added before the channels that use it, a channel
    // before its messages (both are written to the data section at once). Throws McapError
    // for an unknown id or when ids run out.
    std::uint16_t addSchema(std::string_view name, std::string_view encoding, std::string_view data);
    std::uint16_t addChannel(std::uint16_t schema_id, std::string_view topic, std::string_view message_encoding,
                             const std::map<std::string, std::string>& metadata = {});
    // Times in nanoseconds on the recording's clock. Messages may come in any order; readers
    // get them in log-time order through the index.
    void addMessage(std::uint16_t channel_id, std::uint64_t log_time, std::string_view data, std::uint32_t sequence = 0,
                    std::optional<std::uint64_t> publish_time = std::nullopt);

    // Closes the open chunk (if any) and hands everything made so far to the sink.
    void closeChunk();
    // Hands what is made so far (without closing the chunk) to the sink.
    void drain();
    // The file (with a sink: the rest went to it, and "" comes back). The writer is spent afterwards.
    std::string finish();
    bool finished() const { return finished_; }
    std::uint64_t bytesWritten() const { return base_ + out_.size(); }
    std::uint64_t messageCount() const { return message_count_; }

    std::size_t chunkCount() const { return chunk_indexes_.size() + (chunk_messages_ > 0 ? 1 : 0); }

private:
    struct ChunkIndex {
        std::uint64_t start = 0, end = 0, offset = 0, length = 0, index_length = 0, records_size = 0;
        std::map<std::uint16_t, std::uint64_t> index_offsets;
    };
    void flushChunk();
    std::uint64_t pos() const { return base_ + out_.size(); }

    Options options_;
    std::string out_;                       // what is made and not yet drained
    std::uint64_t base_ = 0;                // bytes drained to the sink before out_
    std::uint32_t data_crc_ = 0;            // CRC of the drained bytes (all in the data section)
    std::vector<std::string> schemas_;      // each schema record, for the summary
    std::vector<std::string> channels_;     // each channel record, for the summary
    std::vector<std::uint16_t> channel_schema_;

    std::string chunk_;                     // the open chunk's records
    std::uint64_t chunk_start_ = 0, chunk_end_ = 0;
    std::size_t chunk_messages_ = 0;
    std::map<std::uint16_t, std::vector<std::pair<std::uint64_t, std::uint64_t>>> chunk_index_;  // (log time, offset)
    std::vector<ChunkIndex> chunk_indexes_;

    std::uint64_t message_count_ = 0, start_ = 0, end_ = 0;
    std::map<std::uint16_t, std::uint64_t> channel_counts_;
    bool finished_ = false;
};

}  // namespace sitewalk::core::review
