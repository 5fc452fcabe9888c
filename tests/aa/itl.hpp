#pragma once
// A reader and runner for ITF1788 test files (ITL, Interval Test Framework for IEEE 1788,
// Nehmeier and Heimlich) against aa::Interval in containment mode: a case passes when our result
// contains the expected interval; it is "tightest" when the bounds are equal. Inputs are read
// as the tightest double intervals containing the written numbers (MPFR directed rounding).
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace aa_itl {

struct Summary {
  long cases_seen = 0;
  long cases_run = 0;
  long passed = 0;
  long tightest = 0;
  long failures = 0;
  // Expected [empty] from nonempty inputs (outside the domain): aa::Interval has no empty set;
  // these pass when the result carries a domain flag (DomainClipped, DivisionByZero or
  // Discontinuity).
  long domain_cases = 0;
  long domain_flagged = 0;
  long skipped_empty_input = 0;             // an input is [empty]
  long skipped_nai = 0;                     // an input is [nai]
  long skipped_boolean = 0;                 // a boolean result (equal, subset, interior, ...): not run
  std::map<std::string, long> skipped_ops;  // unsupported operation -> cases
  std::map<std::string, long> run_per_op;
  std::map<std::string, long> tight_per_op;
  // Widening of non-tightest results, in ulps per bound (bounded expected bounds only).
  std::vector<double> widening_ulps;
  long widened_to_unbounded = 0;  // a finite expected bound where ours is infinite
  std::vector<std::string> failure_lines;
  std::vector<std::string> parse_errors;
  // Every non-tightest case ("stmt   got [lo, hi]") when run_file is asked for them.
  std::vector<std::string> loose_lines;

  void merge(const Summary& o);
};

// The bounds of a literal "[a, b]", "[a]", "[entire]" or a bare number as read by the runner: the
// lower bound rounded down and the upper one rounded up where the decimal is not a double (MPFR
// directed rounding). nullopt for [empty], [nai] or an unreadable literal.
std::optional<std::pair<double, double>> parse_interval(const std::string& literal);

// Runs every case of an .itl file. Throws std::runtime_error if the file cannot be read.
// With list_loose, the cases whose result contains the expected one but is not tightest go to
// loose_lines (the runner's --loose OP).
Summary run_file(const std::string& path, const std::string& list_loose = "");

// Prints the summary (cases run, tightest, wider-by, skipped operations, failures).
void print(const std::string& title, const Summary& s);

}  // namespace aa_itl
