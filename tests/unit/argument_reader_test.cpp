// ArgumentReader (host/): values are taken where their option is named, ranges are inclusive for
// integers and open below for numbers, and every mistake names the option and what it expected.
#include <catch2/catch.hpp>

#include <functional>
#include <string>
#include <vector>

#include "vservo/hal/argument_reader.hpp"
#include "vservo/hal/tool_main.hpp"

using vservo::hal::ArgumentReader;
using vservo::hal::UsageError;

namespace {

struct Argv {
  explicit Argv(std::vector<std::string> words) : words_(std::move(words)) {
    for (std::string& w : words_) pointers_.push_back(w.data());
  }
  int argc() const { return static_cast<int>(pointers_.size()); }
  char** argv() { return pointers_.data(); }

 private:
  std::vector<std::string> words_;
  std::vector<char*> pointers_;
};

std::string usage_error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const UsageError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("argument_reader_takes_values_where_their_option_is_named") {
  Argv a({"tool", "--rate", "50", "file.yaml", "--count", "7"});
  ArgumentReader args(a.argc(), a.argv());
  CHECK(args.next() == "--rate");
  CHECK(args.number("--rate", 0.0, 1000.0) == 50.0);
  CHECK(args.next() == "file.yaml");
  CHECK(args.next() == "--count");
  CHECK(args.integer("--count", 1, 7) == 7);  // the high end is allowed
  CHECK(args.done());
}

TEST_CASE("argument_reader_names_the_option_and_what_it_expected") {
  Argv a({"tool", "--count", "0", "--rate", "0", "--rate", "nan", "--count", "3x", "--out"});
  ArgumentReader args(a.argc(), a.argv());
  args.next();
  CHECK(usage_error_of([&] { args.integer("--count", 1, 10); }) == "--count: expected an integer in 1..10, got '0'");
  args.next();
  CHECK(usage_error_of([&] { args.number("--rate", 0.0, 10.0); }).rfind("--rate: expected a number in (0", 0) == 0);
  args.next();
  CHECK_FALSE(usage_error_of([&] { args.number("--rate", 0.0, 10.0); }).empty());  // not a finite number
  args.next();
  CHECK_FALSE(usage_error_of([&] { args.integer("--count", 1, 10); }).empty());  // trailing characters
  args.next();
  CHECK(usage_error_of([&] { args.value("--out"); }) == "--out needs a value");
}
