// A ROS 1 bag's records checked before rosbag reads them (ros_bag_records.h): one pass over the
// file, each chunk's records walked after decompressing it, the index's positions checked last.
#include "harness/formats/ros_bag_records.h"

#include <bzlib.h>
#include <roslz4/lz4s.h>

#include <fstream>
#include <map>
#include <set>
#include <string_view>
#include <vector>

#include "harness/formats/errors.h"

namespace hallway::harness {
namespace {

constexpr std::string_view kMagic = "#ROSBAG V2.0\n";
constexpr std::uint64_t kMaxConnectionDataBytes = 16u << 20;  // a connection's message definition
enum Op : std::uint8_t { kMessage = 2, kBagHeader = 3, kIndex = 4, kChunk = 5, kChunkInfo = 6, kConnection = 7 };

std::uint64_t little_endian(std::string_view bytes) {
  std::uint64_t v = 0;
  for (std::size_t i = bytes.size(); i-- > 0;) v = (v << 8) | std::uint8_t(bytes[i]);
  return v;
}

using Fields = std::map<std::string, std::string, std::less<>>;

// A header: fields of a 4-byte length and name=value. Empty on success, else what is wrong.
std::string parse_fields(std::string_view block, Fields& out) {
  std::size_t at = 0;
  while (at < block.size()) {
    if (block.size() - at < 4) return "a header field's length is cut off";
    const std::uint64_t len = little_endian(block.substr(at, 4));
    at += 4;
    if (len > block.size() - at)
      return "a header field of " + std::to_string(len) + " bytes runs past its header of " +
             std::to_string(block.size()) + " bytes";
    const std::string_view field = block.substr(at, len);
    at += len;
    const std::size_t eq = field.find('=');
    if (eq == std::string_view::npos) return "a header field without '='";
    out[std::string(field.substr(0, eq))] = std::string(field.substr(eq + 1));
  }
  return "";
}

// One record: its header's fields and where its data lies in its container.
struct Record {
  Fields fields;
  std::uint8_t op = 0;
  std::uint64_t data_at = 0, data_len = 0;
};

class RecordWalk {
 public:
  explicit RecordWalk(std::string path) : path_(std::move(path)) {}

  void run() {
    std::ifstream in(path_, std::ios::binary);
    if (!in) return;  // rosbag names the open failure
    in.seekg(0, std::ios::end);
    const std::uint64_t size = std::uint64_t(in.tellg());
    in.seekg(0);
    std::string magic(kMagic.size(), '\0');
    if (!in.read(magic.data(), std::streamsize(magic.size())) || magic != kMagic)
      fail(0, "the file does not start with \"#ROSBAG V2.0\" (format 2.0)");
    std::set<std::uint64_t> chunk_messages;  // of the last chunk, for the index records after it
    for (std::uint64_t pos = kMagic.size(); pos < size;) {
      const Record r = record_at(
          pos, [&](std::uint64_t at, std::uint64_t n) { return file_bytes(in, at, n); }, size);
      top_[pos] = r.op;
      if (r.op == kBagHeader) index_pos_ = u64_field(pos, r, "index_pos");
      if (r.op == kChunk) chunk_messages = walk_chunk(pos, r, data(in, pos, r, kMaxBagChunkBytes));
      if (r.op == kIndex) check_index(pos, r, data(in, pos, r, entries_bytes(pos, r, 12)), chunk_messages);
      if (r.op == kChunkInfo) {
        chunk_positions_.emplace_back(pos, u64_field(pos, r, "chunk_pos"));
        entries_bytes(pos, r, 8);  // (connection, count) pairs
      }
      if (r.op == kConnection) check_connection(pos, data(in, pos, r, kMaxConnectionDataBytes));
      pos = r.data_at + r.data_len;
    }
    if (index_pos_ != 0 && top_.count(index_pos_) == 0)
      fail(0, "the bag header's index_pos " + std::to_string(index_pos_) + " is not the start of a record");
    for (const auto& [at, chunk] : chunk_positions_) {
      const auto it = top_.find(chunk);
      if (it == top_.end() || it->second != kChunk)
        fail(at, "the chunk info's chunk_pos " + std::to_string(chunk) + " is not the start of a chunk");
    }
  }

 private:
  [[noreturn]] void fail(std::uint64_t at, const std::string& what) const {
    throw LogError(path_ + ": not a readable ROS 1 bag: byte " + std::to_string(at) + ": " + what);
  }

  // The record's data, refused beyond max bytes before it is read.
  std::string data(std::ifstream& in, std::uint64_t pos, const Record& r, std::uint64_t max) const {
    if (r.data_len > max)
      fail(pos, "a record (op " + std::to_string(r.op) + ") of " + std::to_string(r.data_len) + " bytes, more than " +
                    std::to_string(max));
    return file_bytes(in, r.data_at, r.data_len);
  }

  // The data of an index or chunk info record: its count field's entries of entry bytes, exactly.
  std::uint64_t entries_bytes(std::uint64_t pos, const Record& r, std::uint64_t entry) const {
    const std::uint64_t count = u64_field(pos, r, "count", 4);
    if (r.data_len != entry * count)
      fail(pos, "a record (op " + std::to_string(r.op) + ") of " + std::to_string(count) + " entries holds " +
                    std::to_string(r.data_len) + " bytes");
    return r.data_len;
  }

  std::string file_bytes(std::ifstream& in, std::uint64_t at, std::uint64_t n) const {
    std::string bytes(n, '\0');
    in.clear();
    in.seekg(std::streamoff(at));
    if (!in.read(bytes.data(), std::streamsize(n))) fail(at, "cannot read " + std::to_string(n) + " bytes");
    return bytes;
  }

  // The record at pos of a container of size bytes (the file, or a chunk), read through bytes(at, n).
  template <typename Bytes>
  Record record_at(std::uint64_t pos, const Bytes& bytes, std::uint64_t size) const {
    Record r;
    if (size - pos < 4) fail(pos, "a record's header length is cut off");
    const std::uint64_t header_len = little_endian(bytes(pos, 4));
    if (header_len > kMaxBagHeaderBytes || header_len + 8 > size - pos)
      fail(pos, "a record header of " + std::to_string(header_len) + " bytes runs past its container of " +
                    std::to_string(size) + " bytes");
    if (const std::string problem = parse_fields(bytes(pos + 4, header_len), r.fields); !problem.empty())
      fail(pos, problem);
    const auto op = r.fields.find("op");
    if (op == r.fields.end() || op->second.size() != 1) fail(pos, "a record without a one-byte op field");
    r.op = std::uint8_t(op->second[0]);
    r.data_len = little_endian(bytes(pos + 4 + header_len, 4));
    r.data_at = pos + 8 + header_len;
    if (r.data_len > size - r.data_at)
      fail(pos, "a record's data of " + std::to_string(r.data_len) + " bytes runs past its container of " +
                    std::to_string(size) + " bytes");
    return r;
  }

  std::uint64_t u64_field(std::uint64_t pos, const Record& r, const std::string& name, std::size_t width = 8) const {
    const auto it = r.fields.find(name);
    if (it == r.fields.end() || it->second.size() != width)
      fail(pos, "the record (op " + std::to_string(r.op) + ") has no " + std::to_string(width) + "-byte " + name);
    return little_endian(it->second);
  }

  // The chunk's records, decompressed; returns the starts of its message records.
  std::set<std::uint64_t> walk_chunk(std::uint64_t pos, const Record& r, std::string data) const {
    const std::uint64_t size = u64_field(pos, r, "size", 4);
    const auto compression = r.fields.find("compression");
    if (compression == r.fields.end()) fail(pos, "a chunk without a compression field");
    if (size > kMaxBagChunkBytes)
      fail(pos, "a chunk of " + std::to_string(size) + " bytes, more than " + std::to_string(kMaxBagChunkBytes));
    if (compression->second != "none") data = decompressed(pos, compression->second, data, size);
    if (data.size() != size) fail(pos, "the chunk holds " + std::to_string(data.size()) + " bytes, not its size");
    std::set<std::uint64_t> messages;
    const auto bytes = [&](std::uint64_t at, std::uint64_t n) { return std::string_view(data).substr(at, n); };
    for (std::uint64_t at = 0; at < size;) {
      const Record inner = record_at(at, bytes, size);
      if (inner.op == kMessage) messages.insert(at);
      if (inner.op == kConnection) check_connection(pos, bytes(inner.data_at, inner.data_len));
      if (inner.op != kMessage && inner.op != kConnection)
        fail(pos, "a chunk holds a record of op " + std::to_string(inner.op) + " (only messages and connections)");
      at = inner.data_at + inner.data_len;
    }
    return messages;
  }

  std::string decompressed(std::uint64_t pos, const std::string& how, std::string& data, std::uint64_t size) const {
    std::string out(size, '\0');
    unsigned int out_len = unsigned(size);
    bool ok = false;
    if (how == "bz2")
      ok = BZ2_bzBuffToBuffDecompress(out.data(), &out_len, data.data(), unsigned(data.size()), 0, 0) == BZ_OK;
    else if (how == "lz4")
      ok = roslz4_buffToBuffDecompress(data.data(), unsigned(data.size()), out.data(), &out_len) == ROSLZ4_OK;
    else
      fail(pos, "a chunk compressed as '" + how + "' (allowed: none, bz2, lz4)");
    if (!ok) fail(pos, "the chunk's " + how + " data does not decompress to its size");
    out.resize(out_len);
    return out;
  }

  // Index data version 1: count entries of (sec, nsec, offset), each offset a message of the chunk.
  void check_index(std::uint64_t pos, const Record& r, const std::string& data,
                   const std::set<std::uint64_t>& chunk_messages) const {
    if (u64_field(pos, r, "ver", 4) != 1) fail(pos, "an index record of a version other than 1");
    for (std::uint64_t k = 0; k < data.size() / 12; ++k)
      if (chunk_messages.count(little_endian(std::string_view(data).substr(12 * k + 8, 4))) == 0)
        fail(pos, "index entry " + std::to_string(k + 1) + " points at no message of the chunk before it");
  }

  // A connection's data is a header too (topic, type, md5sum, message_definition, ...).
  void check_connection(std::uint64_t pos, std::string_view data) const {
    Fields fields;
    if (const std::string problem = parse_fields(data, fields); !problem.empty())
      fail(pos, "a connection record's data: " + problem);
  }

  std::string path_;
  std::map<std::uint64_t, std::uint8_t> top_;  // top-level record starts and their ops
  std::uint64_t index_pos_ = 0;
  std::vector<std::pair<std::uint64_t, std::uint64_t>> chunk_positions_;  // (chunk info, its chunk_pos)
};

}  // namespace

void check_bag_records(const std::string& path) { RecordWalk(path).run(); }

}  // namespace hallway::harness
