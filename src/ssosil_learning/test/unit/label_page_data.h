#pragma once

// The data a labelling page carries (its <script id="page-data"> JSON), read back for tests.

#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "bag_fixtures.h"

namespace ssosil_learning {
namespace test {

inline nlohmann::json labelPageData(const std::string& page) {
  const std::string html = readBinary(page);
  const std::string open = "<script id=\"page-data\" type=\"application/json\">";
  std::size_t from = html.find(open);
  if (from == std::string::npos) throw std::runtime_error(page + ": no page data");
  from += open.size();
  return nlohmann::json::parse(html.substr(from, html.find("</script>", from) - from));
}

}  // namespace test
}  // namespace ssosil_learning
