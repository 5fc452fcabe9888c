#include "itl.hpp"

#include <mpfr.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "aa/aa.hpp"

namespace aa_itl {
namespace {

using aa::Interval;

// A literal interval of the file.
struct Literal {
  enum Kind { Bounded, Empty, Entire, NaI, Number } kind = Bounded;
  double lo = 0.0, hi = 0.0;  // outward rounded (Bounded, Entire) or the number (Number)
};

// The double at or below (dir < 0) / at or above (dir > 0) the written number.
std::optional<double> parse_number(const std::string& text, int dir) {
  std::string t = text;
  std::transform(t.begin(), t.end(), t.begin(), [](unsigned char c) { return std::tolower(c); });
  if (t == "infinity" || t == "+infinity" || t == "inf") return aa::kInf;
  if (t == "-infinity" || t == "-inf") return -aa::kInf;
  mpfr_t x;
  mpfr_init2(x, 53);
  char* end = nullptr;
  const mpfr_rnd_t rnd = dir < 0 ? MPFR_RNDD : MPFR_RNDU;
  mpfr_strtofr(x, t.c_str(), &end, 0, rnd);
  const bool ok = end != nullptr && *end == '\0' && end != t.c_str();
  const double d = mpfr_get_d(x, rnd);
  mpfr_clear(x);
  if (!ok) return std::nullopt;
  return d;
}

std::string trim(const std::string& s) {
  size_t a = 0, b = s.size();
  while (a < b && std::isspace(static_cast<unsigned char>(s[a]))) ++a;
  while (b > a && std::isspace(static_cast<unsigned char>(s[b - 1]))) --b;
  return s.substr(a, b - a);
}

// Parses "[a, b]", "[a]", "[empty]", "[entire]", "[nai]" (a decoration suffix "_com" is
// ignored), or a bare number.
std::optional<Literal> parse_literal(const std::string& tok) {
  Literal l;
  if (tok.empty()) return std::nullopt;
  if (tok[0] != '[') {
    auto v = parse_number(tok, -1);
    auto w = parse_number(tok, 1);
    if (!v || !w || *v != *w) return std::nullopt;  // exponents must be exact
    l.kind = Literal::Number;
    l.lo = l.hi = *v;
    return l;
  }
  const size_t close = tok.find(']');
  if (close == std::string::npos) return std::nullopt;
  std::string body = trim(tok.substr(1, close - 1));
  std::string lower = body;
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
  if (lower == "empty") {
    l.kind = Literal::Empty;
    return l;
  }
  if (lower == "entire") {
    l.kind = Literal::Entire;
    l.lo = -aa::kInf;
    l.hi = aa::kInf;
    return l;
  }
  if (lower == "nai") {
    l.kind = Literal::NaI;
    return l;
  }
  const size_t comma = body.find(',');
  const std::string a = trim(comma == std::string::npos ? body : body.substr(0, comma));
  const std::string b = trim(comma == std::string::npos ? body : body.substr(comma + 1));
  auto lo = parse_number(a, -1), hi = parse_number(b, 1);
  if (!lo || !hi) return std::nullopt;
  l.lo = *lo;
  l.hi = *hi;
  if (l.lo == 0.0) l.lo = 0.0;  // -0 bounds are 0
  if (l.hi == 0.0) l.hi = 0.0;
  return l;
}

// Splits a statement "op a b = r" into tokens: bracketed literals stay whole.
std::vector<std::string> tokens(const std::string& stmt) {
  std::vector<std::string> out;
  size_t i = 0;
  while (i < stmt.size()) {
    if (std::isspace(static_cast<unsigned char>(stmt[i]))) {
      ++i;
      continue;
    }
    size_t j = i;
    if (stmt[i] == '[') {
      j = stmt.find(']', i);
      if (j == std::string::npos) {
        out.push_back(stmt.substr(i));
        break;
      }
      ++j;
      while (j < stmt.size() && !std::isspace(static_cast<unsigned char>(stmt[j]))) ++j;  // decoration
    } else {
      while (j < stmt.size() && !std::isspace(static_cast<unsigned char>(stmt[j]))) ++j;
    }
    out.push_back(stmt.substr(i, j - i));
    i = j;
  }
  return out;
}

std::string strip_comments(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (size_t i = 0; i < text.size(); ++i) {
    if (text.compare(i, 2, "/*") == 0) {
      const size_t e = text.find("*/", i + 2);
      if (e == std::string::npos) break;
      i = e + 1;
    } else if (text.compare(i, 2, "//") == 0) {
      const size_t e = text.find('\n', i);
      if (e == std::string::npos) break;
      i = e;
      out += '\n';
    } else {
      out += text[i];
    }
  }
  return out;
}

Interval to_interval(const Literal& l) { return Interval(l.lo, l.hi); }

// Our result for a supported operation, or nullopt if unsupported.
std::optional<Interval> evaluate(const std::string& op, const std::vector<Literal>& in) {
  auto I = [&](int k) { return to_interval(in[k]); };
  const size_t n = in.size();
  if (n == 1) {
    if (op == "pos") return I(0);
    if (op == "neg") return -I(0);
    if (op == "recip") return recip(I(0));
    if (op == "sqr") return sqr(I(0));
    if (op == "sqrt") return sqrt(I(0));
    if (op == "exp") return exp(I(0));
    if (op == "log") return log(I(0));
    if (op == "sin") return sin(I(0));
    if (op == "cos") return cos(I(0));
    if (op == "tan") return tan(I(0));
    if (op == "atan") return atan(I(0));
    if (op == "asin") return asin(I(0));
    if (op == "acos") return acos(I(0));
    if (op == "sinh") return sinh(I(0));
    if (op == "cosh") return cosh(I(0));
    if (op == "tanh") return tanh(I(0));
    if (op == "exp2") return exp2(I(0));
    if (op == "log2") return log2(I(0));
    if (op == "log10") return log10(I(0));
    if (op == "floor") return floor(I(0));
    if (op == "ceil") return ceil(I(0));
    if (op == "abs") return abs(I(0));
  } else if (n == 2) {
    if (op == "add") return I(0) + I(1);
    if (op == "sub") return I(0) - I(1);
    if (op == "mul") return I(0) * I(1);
    if (op == "div") return I(0) / I(1);
    if (op == "min") return min(I(0), I(1));
    if (op == "max") return max(I(0), I(1));
    if (op == "atan2") return atan2(I(0), I(1));
    if (op == "pow") return pow(I(0), I(1));
    if (op == "pown" && in[1].kind == Literal::Number && std::fabs(in[1].lo) < 0x1p31)
      return pow(I(0), static_cast<int>(in[1].lo));
  }
  return std::nullopt;
}

// Distance in ulps between two finite doubles a <= b (number of doubles stepped over).
double ulps_between(double a, double b) {
  auto key = [](double x) {
    const auto bits = std::bit_cast<std::int64_t>(x);
    return bits < 0 ? std::numeric_limits<std::int64_t>::min() - bits : bits;
  };
  return static_cast<double>(key(b)) - static_cast<double>(key(a));  // may exceed int64
}

}  // namespace

std::optional<std::pair<double, double>> parse_interval(const std::string& literal) {
  const auto l = parse_literal(trim(literal));
  if (!l || l->kind == Literal::Empty || l->kind == Literal::NaI) return std::nullopt;
  return std::pair{l->lo, l->hi};
}

void Summary::merge(const Summary& o) {
  cases_seen += o.cases_seen;
  cases_run += o.cases_run;
  passed += o.passed;
  tightest += o.tightest;
  failures += o.failures;
  domain_cases += o.domain_cases;
  domain_flagged += o.domain_flagged;
  skipped_empty_input += o.skipped_empty_input;
  skipped_nai += o.skipped_nai;
  skipped_boolean += o.skipped_boolean;
  for (auto& [k, v] : o.skipped_ops) skipped_ops[k] += v;
  for (auto& [k, v] : o.run_per_op) run_per_op[k] += v;
  for (auto& [k, v] : o.tight_per_op) tight_per_op[k] += v;
  widening_ulps.insert(widening_ulps.end(), o.widening_ulps.begin(), o.widening_ulps.end());
  widened_to_unbounded += o.widened_to_unbounded;
  failure_lines.insert(failure_lines.end(), o.failure_lines.begin(), o.failure_lines.end());
  parse_errors.insert(parse_errors.end(), o.parse_errors.begin(), o.parse_errors.end());
  loose_lines.insert(loose_lines.end(), o.loose_lines.begin(), o.loose_lines.end());
}

Summary run_file(const std::string& path, const std::string& list_loose) {
  std::ifstream f(path);
  if (!f) throw std::runtime_error("cannot read " + path);
  std::stringstream buf;
  buf << f.rdbuf();
  const std::string text = strip_comments(buf.str());
  Summary s;
  size_t pos = 0;
  while (true) {
    const size_t tc = text.find("testcase", pos);
    if (tc == std::string::npos) break;
    const size_t open = text.find('{', tc), close = text.find('}', open);
    if (open == std::string::npos || close == std::string::npos) break;
    const std::string body = text.substr(open + 1, close - open - 1);
    pos = close + 1;
    std::stringstream stmts(body);
    std::string stmt;
    while (std::getline(stmts, stmt, ';')) {
      stmt = trim(stmt);
      if (stmt.empty()) continue;
      ++s.cases_seen;
      const size_t eq = stmt.find('=');
      if (eq == std::string::npos) {
        s.parse_errors.push_back(stmt);
        continue;
      }
      std::vector<std::string> lhs = tokens(stmt.substr(0, eq)), rhs = tokens(stmt.substr(eq + 1));
      if (lhs.empty() || rhs.empty()) {
        s.parse_errors.push_back(stmt);
        continue;
      }
      const std::string op = lhs[0];
      std::vector<Literal> in;
      bool bad = false, empty_in = false, nai = false;
      for (size_t k = 1; k < lhs.size(); ++k) {
        auto l = parse_literal(lhs[k]);
        if (!l) {
          bad = true;
          break;
        }
        empty_in |= l->kind == Literal::Empty;
        nai |= l->kind == Literal::NaI;
        in.push_back(*l);
      }
      // A "signal EXCEPTION" clause after the result is not part of it.
      for (size_t k = 0; k < rhs.size(); ++k)
        if (rhs[k] == "signal") {
          rhs.resize(k);
          break;
        }
      if (rhs.empty()) {
        s.parse_errors.push_back(stmt);
        continue;
      }
      // Boolean results (equal, subset, interior, isEmpty, ...) and other non-interval ones (the
      // overlap states): aa::Interval answers comparisons with Bool3 over its own ranges, not the
      // set relations of IEEE 1788; skipped and counted.
      const bool word = std::isalpha(static_cast<unsigned char>(rhs[0][0])) && !parse_number(rhs[0], -1);
      if (rhs.size() == 1 && word) {
        ++s.skipped_boolean;
        ++s.skipped_ops[op + (rhs[0] == "true" || rhs[0] == "false" ? " (boolean result)" : " (non-interval result)")];
        continue;
      }
      auto expect = parse_literal(rhs[0]);
      if (bad || !expect || rhs.size() != 1) {
        // several outputs (e.g. two-output division) or an unreadable literal
        if (rhs.size() != 1) {
          ++s.skipped_ops[op + " (two outputs)"];
          continue;
        }
        s.parse_errors.push_back(stmt);
        continue;
      }
      if (nai || expect->kind == Literal::NaI) {
        ++s.skipped_nai;
        continue;
      }
      if (empty_in) {
        ++s.skipped_empty_input;
        continue;
      }
      const std::optional<Interval> got = evaluate(op, in);
      if (!got) {
        ++s.skipped_ops[op];
        continue;
      }
      ++s.cases_run;
      ++s.run_per_op[op];
      if (expect->kind == Literal::Empty) {
        ++s.domain_cases;
        const aa::Flags fl = got->flags();
        if (fl.has(aa::Flag::DomainClipped) || fl.has(aa::Flag::DivisionByZero) || fl.has(aa::Flag::Discontinuity)) {
          ++s.domain_flagged;
          ++s.passed;
        } else {
          ++s.failures;
          s.failure_lines.push_back(stmt + "   (no domain flag; got " + aa::to_string(fl) + ")");
        }
        continue;
      }
      const double elo = expect->lo, ehi = expect->hi;
      if (got->lo() <= elo && ehi <= got->hi()) {
        ++s.passed;
        if (got->lo() == elo && got->hi() == ehi) {
          ++s.tightest;
          ++s.tight_per_op[op];
        } else {
          if (op == list_loose || list_loose == "all") {
            char b[200];
            std::snprintf(b, sizeof b, "   got [%a, %a] %s", got->lo(), got->hi(), aa::to_string(got->flags()).c_str());
            s.loose_lines.push_back(stmt + b);
          }
          for (auto [ours, theirs] : {std::pair{got->lo(), elo}, std::pair{got->hi(), ehi}}) {
            if (ours == theirs) continue;
            if (std::isinf(ours) && std::isfinite(theirs)) {
              ++s.widened_to_unbounded;
              continue;
            }
            if (std::isfinite(ours) && std::isfinite(theirs))
              s.widening_ulps.push_back(ulps_between(std::min(ours, theirs), std::max(ours, theirs)));
          }
        }
      } else {
        ++s.failures;
        char b[200];
        std::snprintf(b, sizeof b, "   got [%a, %a]", got->lo(), got->hi());
        s.failure_lines.push_back(stmt + b);
      }
    }
  }
  return s;
}

void print(const std::string& title, const Summary& s) {
  std::printf("== %s\n", title.c_str());
  std::printf(
      "cases in file %ld, run %ld, passed (contain the expected result) %ld, also tightest %ld, "
      "containment failures %ld\n",
      s.cases_seen, s.cases_run, s.passed, s.tightest, s.failures);
  std::printf("outside the domain (expected [empty]): %ld, all flagged by us: %ld\n", s.domain_cases, s.domain_flagged);
  if (!s.widening_ulps.empty()) {
    std::vector<double> w = s.widening_ulps;
    std::sort(w.begin(), w.end());
    std::printf(
        "non-tightest bounds: %zu, wider by median %.0f ulp, 90th percentile %.0f ulp, max %.3g ulp; "
        "%ld more bounds infinite where the expected one is finite\n",
        w.size(), w[w.size() / 2], w[w.size() * 9 / 10], w.back(), s.widened_to_unbounded);
  }
  std::printf("run per operation (tightest/run):");
  for (auto& [op, n] : s.run_per_op) {
    auto it = s.tight_per_op.find(op);
    std::printf(" %s %ld/%ld", op.c_str(), it == s.tight_per_op.end() ? 0L : it->second, n);
  }
  std::printf(
      "\nskipped: %ld with an [empty] input (aa::Interval has no empty set), %ld with [nai], %ld with a "
      "boolean result (set relations)\n",
      s.skipped_empty_input, s.skipped_nai, s.skipped_boolean);
  std::printf("skipped as unsupported:");
  for (auto& [op, n] : s.skipped_ops) std::printf(" %s (%ld)", op.c_str(), n);
  std::printf("\n");
  for (const auto& l : s.loose_lines) std::printf("LOOSE: %s\n", l.c_str());
  for (const auto& l : s.failure_lines) std::printf("FAIL: %s\n", l.c_str());
  for (const auto& l : s.parse_errors) std::printf("PARSE ERROR: %s\n", l.c_str());
}

}  // namespace aa_itl
