#include "ifom/common/json.hpp"

#include <cstdio>
#include <stdexcept>

namespace ifom::json {
namespace {

constexpr int kIndent = 2; // spaces per level

void write_scalar(std::string &out, const Json &value) {
  if (value.is_binary()) {
    const auto &bytes = value.get_binary();
    if (!bytes.has_subtype() || bytes.subtype() != kFixedNumberSubtype) {
      throw std::logic_error("json::dump: a binary value that is not a fixed number");
    }
    out.append(bytes.begin(), bytes.end());
    return;
  }
  out += value.dump(-1, ' ', false, Json::error_handler_t::replace);
}

void write(std::string &out, const std::string &key, const Json &value, int depth, bool inline_,
           const OneLine &one_line) {
  if (!value.is_structured()) {
    write_scalar(out, value);
    return;
  }
  const bool object = value.is_object();
  out += object ? '{' : '[';
  if (value.empty()) {
    out += object ? '}' : ']';
    return;
  }
  inline_ = inline_ || one_line(key, value, depth);
  const std::string indent(static_cast<std::size_t>(kIndent * (depth + 1)), ' ');
  bool first = true;
  for (auto it = value.begin(); it != value.end(); ++it) {
    out += first ? "" : ",";
    if (inline_) {
      out += first ? "" : " ";
    } else {
      out += "\n" + indent;
    }
    first = false;
    const std::string member_key = object ? it.key() : std::string();
    if (object) {
      write_scalar(out, Json(member_key));
      out += ": ";
    }
    write(out, member_key, *it, depth + 1, inline_, one_line);
  }
  if (!inline_) {
    out += "\n" + std::string(static_cast<std::size_t>(kIndent * depth), ' ');
  }
  out += object ? '}' : ']';
}

} // namespace

std::string fixed_text(double value, int decimals) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  std::string out = text;
  if (out.front() == '-' && out.find_first_not_of("-0.") == std::string::npos) {
    out.erase(0, 1);
  }
  return out;
}

Json fixed(double value, int decimals) {
  const std::string text = fixed_text(value, decimals);
  return Json::binary(Json::binary_t::container_type(text.begin(), text.end()),
                      kFixedNumberSubtype);
}

Json fixed(const std::optional<double> &value, int decimals) {
  return value ? fixed(*value, decimals) : Json(nullptr);
}

bool is_leaf(const Json &value) {
  if (!value.is_structured()) {
    return false;
  }
  for (const auto &member : value) {
    if (member.is_structured()) {
      return false;
    }
  }
  return true;
}

std::string dump(const Json &value, const OneLine &one_line) {
  std::string out;
  write(out, "", value, 0, false, one_line);
  return out;
}

std::string dump_one_line(const Json &value) {
  return dump(value, [](const std::string &, const Json &, int) { return true; });
}

} // namespace ifom::json
