#include "puppet/device.h"

#include <chrono>

namespace ms::puppet {

namespace {
double monotonicSeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
}  // namespace

ReplayBackend::ReplayBackend(std::vector<ReplayEvent> events, double startAt)
    : events_(std::move(events)), offset_(startAt - (events_.empty() ? 0 : events_.front().t)) {}

void ReplayBackend::poll(double now, std::vector<ReplayEvent>& out) {
  while (next_ < events_.size() && events_[next_].t + offset_ <= now) {
    ReplayEvent e = events_[next_++];
    e.t += offset_;
    out.push_back(std::move(e));
  }
}

DeviceStatus ReplayBackend::status() const {
  DeviceStatus s;
  s.connected = !finished();
  s.reports = (long long)next_;
  s.message = finished() ? "replay finished" : "replaying";
  return s;
}

void VirtualGlove::poll(double now, std::vector<ReplayEvent>& out) {
  ReplayEvent e;
  e.t = now;
  e.fingers = state.fingersDeg;
  e.trackerPos = state.trackerPosCm;
  e.trackerEuler = state.trackerEulerDeg;
  e.table = state.table;
  out.push_back(std::move(e));
  ++polls_;
}

DeviceStatus VirtualGlove::status() const { return {true, "virtual glove", polls_, 0}; }

ThreadedDevice::ThreadedDevice(std::string name, Kind kind, std::unique_ptr<Transport> transport, int reportSize)
    : name_(std::move(name)), kind_(kind), transport_(std::move(transport)), reportSize_(reportSize) {
  thread_ = std::thread([this] { run(); });
}

ThreadedDevice::~ThreadedDevice() { stop(); }

void ThreadedDevice::stop() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
}

void ThreadedDevice::run() {
  std::vector<std::uint8_t> buf(size_t(reportSize_ > 0 ? reportSize_ : 64));
  bool open = false;
  while (!stop_) {
    if (!open) {
      std::string err;
      open = transport_->open(&err);
      {
        std::lock_guard<std::mutex> lock(mu_);
        bool was = status_.message == "unplugged";
        status_.connected = open;
        if (open)
          status_.message = was ? "reconnected" : "connected";
        else if (status_.message != "unplugged")
          status_.message = err.empty() ? "not found" : err;
      }
      if (!open) {
        std::this_thread::sleep_for(std::chrono::milliseconds(200));
        continue;
      }
    }
    int n = transport_->read(buf.data(), int(buf.size()), 50);
    if (n < 0) {  // unplugged: keep what was read, try again later
      transport_->close();
      open = false;
      std::lock_guard<std::mutex> lock(mu_);
      status_.connected = false;
      status_.message = "unplugged";
      ++status_.disconnects;
      continue;
    }
    if (n == 0) continue;
    ReplayEvent e;
    e.t = monotonicSeconds();
    std::vector<std::uint8_t> bytes(buf.begin(), buf.begin() + n);
    (kind_ == Kind::hid ? e.hid : e.usb) = std::move(bytes);
    std::lock_guard<std::mutex> lock(mu_);
    queue_.push_back(std::move(e));
    ++status_.reports;
  }
  transport_->close();
}

void ThreadedDevice::poll(double, std::vector<ReplayEvent>& out) {
  std::lock_guard<std::mutex> lock(mu_);
  for (auto& e : queue_) out.push_back(std::move(e));
  queue_.clear();
}

DeviceStatus ThreadedDevice::status() const {
  std::lock_guard<std::mutex> lock(mu_);
  return status_;
}

}  // namespace ms::puppet
