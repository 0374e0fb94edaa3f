// hidapi (hidraw backend) transport for data gloves.
#include <hidapi/hidapi.h>

#include <cwchar>

#include "puppet/device.h"

namespace ms::puppet {

namespace {
std::string narrow(const wchar_t* w) {
  std::string s;
  if (!w) return s;
  for (; *w; ++w) s += *w < 128 ? char(*w) : '?';
  return s;
}

class HidTransport : public Transport {
 public:
  HidTransport(std::string path, int vid, int pid) : path_(std::move(path)), vid_(vid), pid_(pid) {}
  ~HidTransport() override { close(); }
  bool open(std::string* error) override {
    if (hid_init() != 0) {
      if (error) *error = "hidapi could not start";
      return false;
    }
    if (!path_.empty()) {
      dev_ = hid_open_path(path_.c_str());
    } else {
      for (const auto& d : enumerateHid(vid_, pid_)) {
        dev_ = hid_open_path(d.path.c_str());
        if (dev_) break;
      }
    }
    if (!dev_ && error) *error = "no glove found";
    return dev_ != nullptr;
  }
  void close() override {
    if (dev_) hid_close(dev_), dev_ = nullptr;
  }
  int read(std::uint8_t* buf, int size, int timeoutMs) override {
    if (!dev_) return -1;
    return hid_read_timeout(dev_, buf, size_t(size), timeoutMs);
  }

 private:
  std::string path_;
  int vid_, pid_;
  hid_device* dev_ = nullptr;
};
}  // namespace

std::vector<HidDeviceInfo> enumerateHid(int vendorId, int productId) {
  std::vector<HidDeviceInfo> out;
  if (hid_init() != 0) return out;
  hid_device_info* list = hid_enumerate(std::uint16_t(vendorId), std::uint16_t(productId));
  for (hid_device_info* d = list; d; d = d->next)
    out.push_back({d->path ? d->path : "", d->vendor_id, d->product_id, narrow(d->product_string),
                   narrow(d->manufacturer_string), narrow(d->serial_number)});
  hid_free_enumeration(list);
  return out;
}

std::unique_ptr<Transport> makeHidTransport(const std::string& path, int vendorId, int productId) {
  return std::make_unique<HidTransport>(path, vendorId, productId);
}

}  // namespace ms::puppet
