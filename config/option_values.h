// The values of command-line options, checked: each reader names the option, the allowed range or
// names and the text it got, and throws UsageError (exit 2). The command line's structure (which
// options a command takes, --help) is CLI11's, in harness/app/cli.cpp; these readers turn the texts
// it collects into numbers and lists with hallway's messages (harness/app/option_values.h adds the
// readers that know hallway's variants and cores).
#pragma once

#include <string>
#include <vector>

#include "config/config_error.h"

namespace hallway::config {

// A whole number in [lo, hi] ("option --every: expected a whole number in [1, 1000], got '0'").
long long parse_whole_number(const std::string& option, const std::string& text, long long lo, long long hi);
// A finite number in [lo, hi].
double parse_number(const std::string& option, const std::string& text, double lo, double hi);
// "A,B,C" as numbers, each in [lo, hi]; at least one.
std::vector<double> parse_numbers(const std::string& option, const std::string& text, double lo, double hi);
// "a,b,c", each one of `allowed`, repeats dropped, order kept; at least one.
std::vector<std::string> parse_names(const std::string& option, const std::string& text,
                                     const std::vector<std::string>& allowed);
// "a,b,c" split at commas, empty items dropped.
std::vector<std::string> split_list(const std::string& text, char separator = ',');
// "a, b, c": names for a message.
std::string joined(const std::vector<std::string>& names);

}  // namespace hallway::config
