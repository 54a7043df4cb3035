// CycloneDDS entities for the G1's topics. Setup errors become pamor::Error with DDS's reason; the
// per-sample calls only return what happened.
#include "pamor/dds/channel.hpp"

#include <net/if.h>

#include <cstring>
#include <string>

#include "pamor/util/error.hpp"

namespace pamor::dds {

namespace {

[[noreturn]] void fail(const std::string& what, dds_return_t rc) {
  throw Error("DDS: " + what + ": " + dds_strretcode(rc));
}

// Interface names go into an XML document: accept only what interface names are made of.
bool plain_interface_name(const std::string& name) {
  if (name.empty() || name.size() >= IF_NAMESIZE) return false;
  for (const char ch : name) {
    const bool ok = (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9') ||
                    ch == '_' || ch == '-' || ch == '.' || ch == ':' || ch == '@';
    if (!ok) return false;
  }
  return true;
}

// Deletes a QoS object on every path out of a constructor.
struct Qos {
  dds_qos_t* q = dds_create_qos();
  Qos() = default;
  Qos(const Qos&) = delete;
  Qos& operator=(const Qos&) = delete;
  ~Qos() { dds_delete_qos(q); }
};

// The QoS of our endpoints. Unitree's SDK (unitree_sdk2 and its Python twin) creates its writers
// and readers with CycloneDDS's defaults: reliable writers, best-effort readers, volatile,
// KEEP_LAST 1. A reliable writer serves best-effort and reliable readers, and a best-effort reader
// takes from best-effort and reliable writers, so this pair matches Unitree's peers whichever
// reliability they were configured with. KEEP_LAST 1 on both sides: only the newest command or
// state is worth anything at 500 Hz, and a deeper history would only deliver stale samples late
// (and make a reliable writer hold samples back for slow readers).
void set_qos(dds_qos_t* q, bool writer) {
  if (writer) {
    dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, 0);  // never wait inside write()
  } else {
    dds_qset_reliability(q, DDS_RELIABILITY_BEST_EFFORT, 0);
  }
  dds_qset_history(q, DDS_HISTORY_KEEP_LAST, 1);
  dds_qset_durability(q, DDS_DURABILITY_VOLATILE);
}

template <class T>
dds_entity_t make_topic(const Domain& domain, const char* topic) {
  if (topic == nullptr || *topic == '\0') throw Error("DDS: empty topic name");
  const dds_entity_t t = dds_create_topic(domain.participant(), TopicType<T>::descriptor(), topic, nullptr, nullptr);
  if (t < 0) fail(std::string("cannot create topic '") + topic + "'", t);
  return t;
}

void delete_entity(dds_entity_t& e) noexcept {
  if (e > 0) dds_delete(e);  // an entity already deleted with its domain answers an error: ignored
  e = 0;
}

}  // namespace

Domain::Domain(const DomainConfig& config) : config_(config) {
  // DDS domain ids stop at 232: port numbers 7400 + 250 * domain + ... must stay below 65536.
  if (config.domain > 232) throw Error("DDS: domain id " + std::to_string(config.domain) + " is out of range (0..232)");
  const auto id = static_cast<dds_domainid_t>(config.domain);
  if (!config.iface.empty()) {
    if (!plain_interface_name(config.iface)) throw Error("DDS: '" + config.iface + "' is not a network interface name");
    if (if_nametoindex(config.iface.c_str()) == 0) {
      throw Error("DDS: no network interface '" + config.iface + "' on this host");
    }
    const std::string xml = "<CycloneDDS><Domain Id=\"any\"><General><Interfaces><NetworkInterface name=\"" +
                            config.iface + "\"/></Interfaces></General></Domain></CycloneDDS>";
    domain_ = dds_create_domain(id, xml.c_str());
    if (domain_ < 0) {
      const dds_return_t rc = domain_;
      domain_ = 0;
      if (rc == DDS_RETCODE_PRECONDITION_NOT_MET) {
        throw Error("DDS: domain " + std::to_string(config.domain) +
                    " already exists in this process (one Domain per domain id when an interface is named)");
      }
      fail("cannot create domain " + std::to_string(config.domain) + " on interface '" + config.iface + "'", rc);
    }
  }
  participant_ = dds_create_participant(id, nullptr, nullptr);
  if (participant_ < 0) {
    const dds_return_t rc = participant_;
    participant_ = 0;
    delete_entity(domain_);
    fail("cannot create a participant on domain " + std::to_string(config.domain), rc);
  }
}

Domain::~Domain() {
  delete_entity(participant_);
  delete_entity(domain_);
}

template <class T>
Writer<T>::Writer(const Domain& domain, const char* topic) {
  topic_ = make_topic<T>(domain, topic);
  Qos qos;
  set_qos(qos.q, true);
  writer_ = dds_create_writer(domain.participant(), topic_, qos.q, nullptr);
  if (writer_ < 0) {
    const dds_return_t rc = writer_;
    writer_ = 0;
    delete_entity(topic_);
    fail(std::string("cannot create a writer on '") + topic + "'", rc);
  }
}

template <class T>
Writer<T>::~Writer() {
  delete_entity(writer_);
  delete_entity(topic_);
}

template <class T>
bool Writer<T>::write(const T& sample) noexcept {
  return dds_write(writer_, &sample) == DDS_RETCODE_OK;
}

template <class T>
std::size_t Writer<T>::matched_readers() const noexcept {
  dds_publication_matched_status_t st{};
  if (dds_get_publication_matched_status(writer_, &st) != DDS_RETCODE_OK) return 0;
  return st.current_count;
}

template <class T>
Reader<T>::Reader(const Domain& domain, const char* topic) : samples_{}, buffers_{}, infos_{} {
  topic_ = make_topic<T>(domain, topic);
  Qos qos;
  set_qos(qos.q, false);
  reader_ = dds_create_reader(domain.participant(), topic_, qos.q, nullptr);
  if (reader_ < 0) {
    const dds_return_t rc = reader_;
    reader_ = 0;
    delete_entity(topic_);
    fail(std::string("cannot create a reader on '") + topic + "'", rc);
  }
}

template <class T>
Reader<T>::~Reader() {
  delete_entity(reader_);
  delete_entity(topic_);
}

template <class T>
std::size_t Reader<T>::take_latest(T& out) noexcept {
  std::size_t taken = 0;
  const T* newest = nullptr;
  for (;;) {
    // Our own buffers (never loans): DDS deserialises into them, which for these flat types
    // allocates nothing. Set every call, so the pointers never outlive a move of the storage.
    for (std::size_t i = 0; i < kBatch; ++i) buffers_[i] = &samples_[i];
    const dds_return_t n = dds_take(reader_, buffers_, infos_, kBatch, static_cast<std::uint32_t>(kBatch));
    if (n <= 0) break;
    for (dds_return_t i = 0; i < n; ++i) {
      if (!infos_[i].valid_data) continue;
      ++taken;
      newest = &samples_[i];
    }
    if (newest != nullptr) std::memcpy(static_cast<void*>(&out), newest, sizeof(T));
    newest = nullptr;
    if (static_cast<std::size_t>(n) < kBatch) break;
  }
  return taken;
}

template <class T>
std::size_t Reader<T>::matched_writers() const noexcept {
  dds_subscription_matched_status_t st{};
  if (dds_get_subscription_matched_status(reader_, &st) != DDS_RETCODE_OK) return 0;
  return st.current_count;
}

template class Writer<LowCmd>;
template class Writer<LowState>;
template class Reader<LowCmd>;
template class Reader<LowState>;

}  // namespace pamor::dds
