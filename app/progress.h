// A one-line progress bar on stderr, shown only when stderr is a terminal.
#pragma once

#include <string>

namespace ms::cli {

class ProgressBar {
 public:
  explicit ProgressBar(std::string label);
  ~ProgressBar();
  void update(int done, int total, const std::string& item);

 private:
  std::string label_;
  bool tty_;
  bool drawn_ = false;
};

}  // namespace ms::cli
