#pragma once

// Private to the model layer: torch's CPU autocast switched for one pass.
#include <ATen/autocast_mode.h>

namespace ssosil_learning {

// Autocast to bf16 (on) or off for the scope, restoring the caller's state. The weights cast
// while autocast is on are cached; the cache is cleared when the outermost enabling scope
// ends, so the next pass casts the weights the optimizer has updated since.
class AutocastScope {
 public:
  explicit AutocastScope(bool bf16)
      : was_enabled_(at::autocast::is_cpu_enabled()),
        was_dtype_(at::autocast::get_autocast_cpu_dtype()),
        on_(bf16) {
    if (!on_ && !was_enabled_) return;
    at::autocast::set_cpu_enabled(on_);
    if (on_) {
      at::autocast::set_autocast_cpu_dtype(at::kBFloat16);
      at::autocast::increment_nesting();
    }
  }
  ~AutocastScope() {
    if (!on_ && !was_enabled_) return;
    if (on_ && at::autocast::decrement_nesting() == 0) at::autocast::clear_cache();
    at::autocast::set_cpu_enabled(was_enabled_);
    at::autocast::set_autocast_cpu_dtype(was_dtype_);
  }
  AutocastScope(const AutocastScope&) = delete;
  AutocastScope& operator=(const AutocastScope&) = delete;

 private:
  bool was_enabled_;
  at::ScalarType was_dtype_;
  bool on_;
};

}  // namespace ssosil_learning
