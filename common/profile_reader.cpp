#include "common/profile_reader.h"

#include <cmath>
#include <sstream>
#include <toml++/toml.h>
#include <vector>

#include "common/atomic_file.h"
#include "common/error.h"

namespace common {

struct ProfileReader::Impl {
  toml::table table;
};

namespace {

toml::table parse_or_throw(const std::string& text, const std::string& origin) {
  try {
    return toml::parse(text, origin);
  } catch (const toml::parse_error& e) {
    const auto& where = e.source().begin;
    std::ostringstream msg;
    msg << origin << ":" << where.line << ":" << where.column << ": " << e.description();
    throw InputError(msg.str());
  }
}

std::string type_name(const toml::node& node) {
  switch (node.type()) {
    case toml::node_type::table:
      return "a table";
    case toml::node_type::array:
      return "an array";
    case toml::node_type::string:
      return "a string";
    case toml::node_type::integer:
      return "an integer";
    case toml::node_type::floating_point:
      return "a number";
    case toml::node_type::boolean:
      return "a boolean";
    default:
      return "a date or time";
  }
}

std::string format_number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// Every leaf key in file order, dotted, so finish() names the first stray one.
void collect_leaf_keys(const toml::table& table, const std::string& prefix,
                       std::vector<std::pair<std::string, toml::source_position>>& out) {
  for (const auto& [key, node] : table) {
    const std::string dotted = prefix.empty() ? std::string(key.str()) : prefix + "." + std::string(key.str());
    const auto* array = node.as_array();
    if (const auto* sub = node.as_table()) {
      collect_leaf_keys(*sub, dotted, out);
    } else if (array && array->is_array_of_tables()) {  // [[machine]]: machine[0].name, machine[1].name, ...
      for (std::size_t i = 0; i < array->size(); ++i)
        collect_leaf_keys(*array->get(i)->as_table(), dotted + "[" + std::to_string(i) + "]", out);
    } else {
      out.emplace_back(dotted, node.source().begin);
    }
  }
}

}  // namespace

ProfileReader::ProfileReader(const std::filesystem::path& path) : ProfileReader(read_file(path), path.string()) {}

ProfileReader::ProfileReader(const std::string& toml_text, std::string origin)
    : impl_(std::make_unique<Impl>()), origin_(std::move(origin)) {
  impl_->table = parse_or_throw(toml_text, origin_);
}

ProfileReader::~ProfileReader() = default;

void ProfileReader::fail(const std::string& key, const std::string& reason) const {
  throw InputError(origin_ + ": " + key + ": " + reason);
}

bool ProfileReader::has(const std::string& key) const { return static_cast<bool>(impl_->table.at_path(key)); }

double ProfileReader::number(const std::string& key, double min, double max) {
  read_keys_.insert(key);
  const auto node = impl_->table.at_path(key);
  if (!node) fail(key, "missing (a number is required)");
  double value = 0;
  if (const auto i = node.value_exact<std::int64_t>()) {
    value = static_cast<double>(*i);
  } else if (const auto d = node.value_exact<double>()) {
    value = *d;
  } else {
    fail(key, "expected a number, found " + type_name(*node.node()));
  }
  if (!std::isfinite(value)) fail(key, "must be finite");
  if (value < min || value > max)
    fail(key, format_number(value) + " is out of range [" + format_number(min) + ", " + format_number(max) + "]");
  return value;
}

std::int64_t ProfileReader::integer(const std::string& key, std::int64_t min, std::int64_t max) {
  read_keys_.insert(key);
  const auto node = impl_->table.at_path(key);
  if (!node) fail(key, "missing (an integer is required)");
  const auto value = node.value_exact<std::int64_t>();
  if (!value) fail(key, "expected an integer, found " + type_name(*node.node()));
  if (*value < min || *value > max)
    fail(key, std::to_string(*value) + " is out of range [" + std::to_string(min) + ", " + std::to_string(max) + "]");
  return *value;
}

bool ProfileReader::boolean(const std::string& key) {
  read_keys_.insert(key);
  const auto node = impl_->table.at_path(key);
  if (!node) fail(key, "missing (true or false is required)");
  const auto value = node.value_exact<bool>();
  if (!value) fail(key, "expected true or false, found " + type_name(*node.node()));
  return *value;
}

std::string ProfileReader::string(const std::string& key) {
  read_keys_.insert(key);
  const auto node = impl_->table.at_path(key);
  if (!node) fail(key, "missing (a string is required)");
  const auto value = node.value_exact<std::string>();
  if (!value) fail(key, "expected a string, found " + type_name(*node.node()));
  return *value;
}

std::string ProfileReader::choice(const std::string& key, std::initializer_list<const char*> allowed) {
  const std::string value = string(key);
  std::string list;
  for (const char* a : allowed) {
    if (value == a) return value;
    list += (list.empty() ? "" : ", ") + std::string(a);
  }
  fail(key, "'" + value + "' is not one of: " + list);
}

double ProfileReader::number_or(const std::string& key, double fallback, double min, double max) {
  if (!has(key)) return read_keys_.insert(key), fallback;
  return number(key, min, max);
}

std::int64_t ProfileReader::integer_or(const std::string& key, std::int64_t fallback, std::int64_t min,
                                       std::int64_t max) {
  if (!has(key)) return read_keys_.insert(key), fallback;
  return integer(key, min, max);
}

bool ProfileReader::boolean_or(const std::string& key, bool fallback) {
  if (!has(key)) return read_keys_.insert(key), fallback;
  return boolean(key);
}

std::string ProfileReader::string_or(const std::string& key, const std::string& fallback) {
  if (!has(key)) return read_keys_.insert(key), fallback;
  return string(key);
}

std::string ProfileReader::choice_or(const std::string& key, const std::string& fallback,
                                     std::initializer_list<const char*> allowed) {
  if (!has(key)) return read_keys_.insert(key), fallback;
  return choice(key, allowed);
}

std::size_t ProfileReader::table_count(const std::string& key) {
  const auto node = impl_->table.at_path(key);
  if (!node) return 0;
  const auto* array = node.as_array();
  if (!array || !array->is_array_of_tables())
    fail(key, "must be tables ([[" + key + "]]), not " + type_name(*node.node()));
  return array->size();
}

void ProfileReader::finish() const {
  std::vector<std::pair<std::string, toml::source_position>> keys;
  collect_leaf_keys(impl_->table, "", keys);
  for (const auto& [key, where] : keys) {
    if (!read_keys_.count(key))
      throw InputError(origin_ + ":" + std::to_string(where.line) + ": " + key + ": unknown key");
  }
}

}  // namespace common
