#include "app/gui_pen.h"

#include <X11/Xlib.h>
#include <X11/extensions/XInput2.h>

#include <algorithm>
#include <cstring>

namespace ms::app {

namespace {
double normalise(const PenValuator& v, double value) {
  return v.max > v.min ? std::clamp((value - v.min) / (v.max - v.min), 0.0, 1.0) : 0.0;
}
double tiltDegrees(const PenValuator& v, double value) {
  // Wacom reports tilt as -64..63 (degrees); other ranges are scaled onto that.
  if (v.min >= -90 && v.max <= 90) return value;
  return (normalise(v, value) * 2 - 1) * 64;
}
}  // namespace

PenReading decodePenValuators(const PenDevice& d, const unsigned char* mask, int maskBytes, const double* values,
                              int valueCount, PenReading r) {
  r.eraser = d.eraser;
  int k = 0;
  for (int bit = 0; bit < maskBytes * 8 && k < valueCount; ++bit) {
    if (!(mask[bit >> 3] & (1 << (bit & 7)))) continue;
    double v = values[k++];
    if (bit == d.pressure.number) r.pressure = normalise(d.pressure, v);
    else if (bit == d.tiltX.number) r.tiltX = tiltDegrees(d.tiltX, v);
    else if (bit == d.tiltY.number) r.tiltY = tiltDegrees(d.tiltY, v);
  }
  return r;
}

std::unique_ptr<PenInput> PenInput::open() {
  Display* dpy = XOpenDisplay(nullptr);
  if (!dpy) return nullptr;
  int event, error, opcode;
  int major = 2, minor = 1;
  if (!XQueryExtension(dpy, "XInputExtension", &opcode, &event, &error) ||
      XIQueryVersion(dpy, &major, &minor) != Success) {
    XCloseDisplay(dpy);
    return nullptr;
  }
  std::unique_ptr<PenInput> p(new PenInput);
  p->display_ = dpy;
  p->opcode_ = opcode;
  p->findDevices();
  unsigned char mask[XIMaskLen(XI_LASTEVENT)] = {};
  XISetMask(mask, XI_RawMotion);
  XISetMask(mask, XI_HierarchyChanged);
  XIEventMask em{XIAllDevices, int(sizeof mask), mask};
  XISelectEvents(dpy, DefaultRootWindow(dpy), &em, 1);
  XFlush(dpy);
  return p;
}

PenInput::~PenInput() {
  if (display_) XCloseDisplay(static_cast<Display*>(display_));
}

void PenInput::findDevices() {
  Display* dpy = static_cast<Display*>(display_);
  devices_.clear();
  int n = 0;
  XIDeviceInfo* info = XIQueryDevice(dpy, XIAllDevices, &n);
  for (int i = 0; i < n; ++i) {
    PenDevice d;
    d.id = info[i].deviceid;
    d.name = info[i].name ? info[i].name : "";
    std::string lower = d.name;
    std::transform(lower.begin(), lower.end(), lower.begin(), ::tolower);
    d.eraser = lower.size() >= 6 && lower.compare(lower.size() - 6, 6, "eraser") == 0;
    for (int c = 0; c < info[i].num_classes; ++c) {
      if (info[i].classes[c]->type != XIValuatorClass) continue;
      auto* v = reinterpret_cast<XIValuatorClassInfo*>(info[i].classes[c]);
      char* label = v->label ? XGetAtomName(dpy, v->label) : nullptr;
      if (!label) continue;
      PenValuator pv{v->number, v->min, v->max};
      if (!std::strcmp(label, "Abs Pressure")) d.pressure = pv;
      else if (!std::strcmp(label, "Abs Tilt X")) d.tiltX = pv;
      else if (!std::strcmp(label, "Abs Tilt Y")) d.tiltY = pv;
      XFree(label);
    }
    if (d.pressure.number >= 0) devices_.push_back(d);
  }
  XIFreeDeviceInfo(info);
}

void PenInput::poll() {
  Display* dpy = static_cast<Display*>(display_);
  while (XPending(dpy)) {
    XEvent ev;
    XNextEvent(dpy, &ev);
    if (ev.xcookie.type != GenericEvent || ev.xcookie.extension != opcode_ || !XGetEventData(dpy, &ev.xcookie))
      continue;
    if (ev.xcookie.evtype == XI_HierarchyChanged) findDevices();
    if (ev.xcookie.evtype == XI_RawMotion) {
      auto* raw = static_cast<XIRawEvent*>(ev.xcookie.data);
      bool fromPen = false;
      for (const auto& d : devices_)
        if (d.id == raw->sourceid || d.id == raw->deviceid) {
          reading_ = decodePenValuators(d, raw->valuators.mask, raw->valuators.mask_len, raw->raw_values,
                                        raw->valuators.mask_len * 8, reading_);
          fromPen = true;
        }
      if (!fromPen) reading_ = PenReading{};  // a mouse moved: full pressure, no tilt
    }
    XFreeEventData(dpy, &ev.xcookie);
  }
}

}  // namespace ms::app
