// ifom_param_doc [FILE]: the parameter tables of docs/configuration.md from the
// parameter spec (ifom/common/param_spec.hpp). Without FILE it prints the document read
// from standard input with its generated tables made anew; with FILE it rewrites FILE
// in place. tests/unit/config/test_param_spec.cpp fails when the doc and the spec differ.
// Exit codes: 0 written, 1 a generated section is malformed or FILE cannot be written.
#include "ifom/common/param_spec.hpp"

#include <fstream>
#include <iostream>
#include <iterator>
#include <sstream>
#include <stdexcept>
#include <string>

int main(int argc, char **argv) {
  try {
    if (argc < 2) {
      const std::string text{std::istreambuf_iterator<char>(std::cin), {}};
      std::cout << ifom::config::with_generated_tables(text);
      return 0;
    }
    std::ifstream in(argv[1]);
    std::stringstream text;
    text << in.rdbuf();
    const std::string out = ifom::config::with_generated_tables(text.str());
    std::ofstream(argv[1]) << out;
    return 0;
  } catch (const std::exception &e) {
    std::cerr << "ifom_param_doc: " << e.what() << "\n";
    return 1;
  }
}
