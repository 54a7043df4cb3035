// A thin RAII layer over CycloneDDS's C API for the G1's topics: a Domain (one participant on one
// DDS domain, optionally held to one network interface), and a Writer and a Reader per topic.
// Construction throws pamor::Error with DDS's reason; write() and take_latest() never throw and
// allocate nothing, so they can run in the control loop.
#pragma once

#include <dds/dds.h>

#include <cstddef>
#include <cstdint>
#include <string>

#include "pamor/dds/messages.hpp"

namespace pamor::dds {

struct DomainConfig {
  /// The DDS domain id: 0 on the robot, 1 in Unitree's simulator configuration.
  std::uint32_t domain = 0;
  /// The network interface to use, e.g. "lo" or "eth0". Empty: CycloneDDS's own choice, which
  /// also honours CYCLONEDDS_URI; a name replaces that configuration with one that uses only this
  /// interface.
  std::string iface;
};

/// One DDS participant. A domain id can be held by one Domain per process at a time when an
/// interface is named (the interface is a property of the whole domain in CycloneDDS).
class Domain {
 public:
  explicit Domain(const DomainConfig& config);
  ~Domain();
  Domain(const Domain&) = delete;
  Domain& operator=(const Domain&) = delete;

  dds_entity_t participant() const noexcept { return participant_; }
  const DomainConfig& config() const noexcept { return config_; }

 private:
  DomainConfig config_;
  dds_entity_t domain_ = 0;  ///< explicitly created domain (0: implicit, owned by the participant)
  dds_entity_t participant_ = 0;
};

/// The topic type descriptor of a message type (specialised for the unitree_hg types we use).
template <class T>
struct TopicType;
template <>
struct TopicType<LowCmd> {
  static const dds_topic_descriptor_t* descriptor() noexcept { return &unitree_hg_msg_dds__LowCmd__desc; }
};
template <>
struct TopicType<LowState> {
  static const dds_topic_descriptor_t* descriptor() noexcept { return &unitree_hg_msg_dds__LowState__desc; }
};

/// Publishes samples of T on a topic. Reliable, so that it matches best-effort and reliable
/// readers alike; history KEEP_LAST 1 and no blocking: a newer command supersedes an older one.
/// Destroy writers before their Domain (deleting a domain deletes its entities anyway).
template <class T>
class Writer {
 public:
  Writer(const Domain& domain, const char* topic);
  ~Writer();
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;

  /// Sends one sample; false when DDS refused it (nothing is retried).
  bool write(const T& sample) noexcept;
  /// How many readers currently match (0 also on error).
  std::size_t matched_readers() const noexcept;
  dds_entity_t entity() const noexcept { return writer_; }

 private:
  dds_entity_t topic_ = 0;
  dds_entity_t writer_ = 0;
};

/// Receives samples of T from a topic. Best-effort, so that it matches best-effort and reliable
/// writers alike; history KEEP_LAST 1: only the newest sample matters.
template <class T>
class Reader {
 public:
  Reader(const Domain& domain, const char* topic);
  ~Reader();
  Reader(const Reader&) = delete;
  Reader& operator=(const Reader&) = delete;

  /// Takes every waiting sample into preallocated storage (no allocation: the types hold no
  /// pointers), copies the newest into `out`, returns how many were taken (0: none new, `out`
  /// untouched). Samples that only report a writer's disappearance are consumed but not counted.
  std::size_t take_latest(T& out) noexcept;
  /// How many writers currently match (0 also on error).
  std::size_t matched_writers() const noexcept;
  dds_entity_t entity() const noexcept { return reader_; }

 private:
  static constexpr std::size_t kBatch = 4;
  dds_entity_t topic_ = 0;
  dds_entity_t reader_ = 0;
  T samples_[kBatch];
  void* buffers_[kBatch];
  dds_sample_info_t infos_[kBatch];
};

extern template class Writer<LowCmd>;
extern template class Writer<LowState>;
extern template class Reader<LowCmd>;
extern template class Reader<LowState>;

}  // namespace pamor::dds
