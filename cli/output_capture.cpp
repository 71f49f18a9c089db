// SPDX-License-Identifier: Apache-2.0
#include "cli/output_capture.h"

#include <iostream>
#include <mutex>
#include <streambuf>

namespace clay::cli {
namespace {

thread_local std::ostream* tTarget = nullptr;

// std::cout's buffer once a capture has been asked for: each write goes to the writing
// thread's target, or to the original buffer when the thread has none. It holds no
// characters itself, so nothing written before or after a capture is mixed into it.
class ThreadRoutedBuffer : public std::streambuf {
 public:
  explicit ThreadRoutedBuffer(std::streambuf* original) : original_(original) {}

 protected:
  int overflow(int c) override {
    if (traits_type::eq_int_type(c, traits_type::eof())) return traits_type::not_eof(c);
    return destination()->sputc(traits_type::to_char_type(c));
  }
  std::streamsize xsputn(const char* s, std::streamsize n) override {
    return destination()->sputn(s, n);
  }
  int sync() override { return destination()->pubsync(); }

 private:
  std::streambuf* destination() const { return tTarget ? tTarget->rdbuf() : original_; }
  std::streambuf* original_;
};

void routeCout() {
  static std::once_flag once;
  std::call_once(once, [] {
    static ThreadRoutedBuffer buffer(std::cout.rdbuf());
    std::cout.flush();
    std::cout.rdbuf(&buffer);
  });
}

}  // namespace

ScopedCoutCapture::ScopedCoutCapture(std::ostream* target)
    : previous_(tTarget), active_(target != nullptr) {
  if (!active_) return;
  routeCout();
  std::cout.flush();
  tTarget = target;
}

ScopedCoutCapture::~ScopedCoutCapture() {
  if (!active_) return;
  std::cout.flush();
  tTarget = previous_;
}

}  // namespace clay::cli
