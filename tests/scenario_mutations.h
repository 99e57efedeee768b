#pragma once
// Mutations of scenario documents for tests/test_fuzz_scenario.cpp: on the parsed document (hostile values,
// deleted, misspelt, moved and added keys, emptied and nested containers) and on the raw text (truncation,
// flipped and overwritten bytes, deleted and duplicated ranges and lines, inserted tokens, deep brackets).
// Deterministic for a seed on every standard library.
#include <cctype>
#include <cstdint>
#include <limits>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <vector>

namespace snakesim::fuzz {

using nlohmann::json;

// Deterministic on every standard library: mt19937_64's sequence is specified, distributions are not.
class Rng {
 public:
  explicit Rng(uint64_t seed) : g_(seed) {}
  size_t below(size_t k) { return k == 0 ? 0 : static_cast<size_t>(g_() % k); }
  bool percent(unsigned p) { return below(100) < p; }
  template <class T>
  const T& pick(const std::vector<T>& v) {
    return v[below(v.size())];
  }

 private:
  std::mt19937_64 g_;
};

// Every node below the root, as a JSON pointer.
inline void Paths(const json& j, const json::json_pointer& p, std::vector<json::json_pointer>& out,
                  int depth = 0) {
  if (depth > 64) return;  // inside deep nesting: the outer levels are enough
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it) {
      out.push_back(p / it.key());
      Paths(*it, p / it.key(), out, depth + 1);
    }
  } else if (j.is_array()) {
    for (size_t i = 0; i < j.size(); ++i) {
      out.push_back(p / i);
      Paths(j[i], p / i, out, depth + 1);
    }
  }
}

// Every key anywhere in the document (to move keys where they do not belong).
inline void Keys(const json& j, std::vector<std::string>& out, int depth = 0) {
  if (depth > 64) return;
  if (j.is_object())
    for (auto it = j.begin(); it != j.end(); ++it) {
      out.push_back(it.key());
      Keys(*it, out, depth + 1);
    }
  else if (j.is_array())
    for (const json& e : j) Keys(e, out, depth + 1);
}

inline json Nested(int depth, json leaf) {
  json v = std::move(leaf);
  for (int d = 0; d < depth; ++d) {
    json w = json::array();
    w.push_back(std::move(v));
    v = std::move(w);
  }
  return v;
}

// A hostile replacement for `cur`.
inline json EvilValue(Rng& rng, const json& cur) {
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  if (cur.is_number() && rng.percent(40)) {
    const double x = cur.get<double>();
    const std::vector<double> f = {-1., 0., 10., 1e6, 1e-6, 1e300, -1e300, 0.5};
    if (cur.is_number_integer() && rng.percent(50)) {
      const long long k = cur.get<long long>();
      return rng.pick(std::vector<long long>{k + 1, k - 1, -k, 0, 2 * k, k * 1000});
    }
    return x * rng.pick(f);
  }
  switch (rng.below(30)) {
    case 0:
      return "hello";
    case 1:
      return "";
    case 2:
      return rng.pick(std::vector<std::string>{"NaN", "nan", "-inf", "Infinity", "1e400", "0x10", "1"});
    case 3:
      return rng.percent(50);
    case 4:
      return nullptr;
    case 5:
      return json::array();
    case 6:
      return json::object();
    case 7:
      return json::array({1, 2, 3});
    case 8:
      return json{{"a", 1}};
    case 9:
      return 0;
    case 10:
      return -1;
    case 11:
      return -1e-300;
    case 12:
      return 5e-324;  // the smallest denormal
    case 13:
      return 1e308;
    case 14:
      return -1e308;
    case 15:
      return 2147483647;
    case 16:
      return 2147483648LL;
    case 17:
      return -2147483649LL;
    case 18:
      return std::numeric_limits<int64_t>::max();
    case 19:
      return std::numeric_limits<uint64_t>::max();
    case 20:
      return rng.pick(std::vector<double>{1e6, -1e6, 1.5, 3., 1000., 1001., 2., 1., 1e-5, 0.05, 0.1});
    case 21:
      return nan;  // survives only the direct ParseScenario path (dump() writes null)
    case 22:
      return rng.percent(50) ? inf : -inf;
    case 23:
      return Nested(static_cast<int>(rng.pick(std::vector<size_t>{2, 64, 500, 2000})), 1);
    case 24:
      return json::array({nan, 1., 2.});
    case 25:
      return json(std::vector<double>(rng.below(2000), 1.));
    case 26:
      return json::array({json::array(), json::object()});
    case 27:
      return std::string(100000, 'x');
    case 28:
      return cur.is_number() ? json(cur.dump()) : json(42);  // "0.001" instead of 0.001
    default:
      return json(std::vector<int>(3, -1));
  }
}

inline std::string Typo(Rng& rng, std::string k) {
  if (k.empty()) return "x";
  const size_t i = rng.below(k.size());
  switch (rng.below(5)) {
    case 0:
      k.erase(i, 1);
      break;
    case 1:
      k.insert(i, 1, static_cast<char>('a' + rng.below(26)));
      break;
    case 2:
      if (i + 1 < k.size())
        std::swap(k[i], k[i + 1]);
      else
        k += "s";
      break;
    case 3:
      k[i] = static_cast<char>(std::toupper(static_cast<unsigned char>(k[i])));
      break;
    default:
      k += "_";
      break;
  }
  return k;
}

// One mutation of the document (a no-op when the picked node does not suit it).
inline void MutateJson(Rng& rng, json& doc) {
  std::vector<json::json_pointer> paths;
  Paths(doc, json::json_pointer(), paths);
  if (paths.empty()) {
    doc["robot"] = EvilValue(rng, json());
    return;
  }
  const json::json_pointer p = rng.pick(paths);
  json& node = doc[p];
  json& parent = doc[p.parent_pointer()];
  const std::string last = p.back();
  switch (rng.below(10)) {
    case 0:
    case 1:
    case 2:
    case 3:  // replace the value
      node = EvilValue(rng, node);
      break;
    case 4:  // delete the key or element
      if (parent.is_object())
        parent.erase(last);
      else
        parent.erase(static_cast<size_t>(std::stoul(last)));
      break;
    case 5:  // misspell the key
      if (parent.is_object()) {
        json v = std::move(node);
        parent.erase(last);
        parent[Typo(rng, last)] = std::move(v);
      }
      break;
    case 6: {  // a key from elsewhere in the document, here
      std::vector<std::string> keys;
      Keys(doc, keys);
      json& target = node.is_object() ? node : parent;
      if (target.is_object() && !keys.empty()) {
        const std::string k = rng.pick(keys);
        target[k] = rng.percent(50) ? EvilValue(rng, json()) : json(1);
      }
      break;
    }
    case 7:  // empty or grow an array, or make an empty object
      if (node.is_array()) {
        if (rng.percent(50))
          node = json::array();
        else
          node.push_back(node.empty() ? json(1) : json(node.back()));
      } else if (node.is_object()) {
        node = json::object();
      } else {
        node = json::array();
      }
      break;
    case 8:  // wrap in deep nesting
      node = Nested(static_cast<int>(rng.pick(std::vector<size_t>{1, 3, 200, 2000})), std::move(node));
      break;
    default:  // swap the type of the container
      if (node.is_array())
        node = json{{"0", node.empty() ? json(0) : json(node[0])}};
      else if (node.is_object())
        node = json::array({1});
      else
        node = json::array({node});
      break;
  }
}

inline void MutateText(Rng& rng, std::string& t) {
  if (t.empty()) {
    t = "{";
    return;
  }
  const size_t i = rng.below(t.size());
  switch (rng.below(9)) {
    case 0:
      t.resize(i);
      break;  // truncated
    case 1:
      for (size_t k = 0, m = 1 + rng.below(4); k < m; ++k)
        t[rng.below(t.size())] ^= static_cast<char>(1 << rng.below(8));
      break;
    case 2:
      t[i] = static_cast<char>(rng.below(256));
      break;  // includes NUL and bytes >= 0x80
    case 3:
      t.erase(i, rng.below(40));
      break;
    case 4:
      t.insert(i, t.substr(i, rng.below(60)));
      break;
    case 5: {  // a line twice: a duplicate key when it holds one
      const size_t a = t.rfind('\n', i), b = t.find('\n', i);
      if (a != std::string::npos && b != std::string::npos) t.insert(b, t.substr(a, b - a));
      break;
    }
    case 6: {
      static const std::vector<std::string> tok = {",",       "{",       "}",    "[",     "]",   ":",
                                                   "\"",      "//",      "/*",   "1e999", "-",   "NaN",
                                                   "\\u0000", "\\ud800", "true", "null",  "\xff"};
      t.insert(i, rng.pick(tok));
      break;
    }
    case 7: {  // deep brackets as a value
      const size_t d = rng.pick(std::vector<size_t>{10, 1000, 200000});
      const size_t colon = t.find(':', i);
      if (colon != std::string::npos) t.insert(colon + 1, std::string(d, '[') + "1" + std::string(d, ']'));
      break;
    }
    default:
      t = t.substr(i);  // the head cut off
  }
}

}  // namespace snakesim::fuzz
