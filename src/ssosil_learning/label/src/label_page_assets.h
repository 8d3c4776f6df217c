#pragma once

// The labelling page's HTML template and script (label/web/), compiled in by CMake so the
// tool finds them without an install path. Private to the label layer.

namespace ssosil_learning {
namespace detail {

extern const char* const LABEL_PAGE_HTML;    // holds {{TITLE}} and {{DATA}}
extern const char* const LABEL_PAGE_SCRIPT;  // label_demos.js

}  // namespace detail
}  // namespace ssosil_learning
