// The record structure of a ROS 1 bag (format 2.0, wiki.ros.org/Bags/Format/2.0), checked before
// rosbag_storage reads it. rosbag trusts a bag's length fields and positions: ros::Header::parse
// copies a header field's bytes past the end of its header when the field's length says so (a heap
// over-read that fuzz/fuzz_ros_bag.cpp found in Debian's library), and the index's offsets are
// followed into whatever bytes they name. So, before rosbag opens the file:
// - every record (header length, header, data length, data) lies within the file, or within its
//   chunk, decompressed as rosbag decompresses it (none, bz2, lz4), and every header field (length,
//   then name=value) within its header; a connection record's data is such a header too;
// - the positions rosbag follows are the starts of records of the right kind: the bag header's
//   index_pos (a top-level record, or 0: unindexed, which rosbag refuses itself), each chunk info's
//   chunk_pos (a chunk), each index entry's offset (a message record of the chunk before it);
// - the index's data holds exactly its entries; a chunk is at most kMaxBagChunkBytes decompressed.
// Memory: one record's header and one chunk at a time, never the file.
#pragma once

#include <cstdint>
#include <string>

namespace hallway::harness {

inline constexpr std::uint64_t kMaxBagChunkBytes = 256ull << 20;  // rosbag writes 768 KiB chunks
inline constexpr std::uint32_t kMaxBagHeaderBytes = 1u << 20;     // a record's header (a few fields)

// Throws LogError "<path>: not a readable ROS 1 bag: byte N: ..." naming the offset of the first
// record at fault; a file that does not start with "#ROSBAG V2.0\n" (format 2.0) is refused at byte
// 0. A file that cannot be opened is left to rosbag's own error.
void check_bag_records(const std::string& path);

}  // namespace hallway::harness
