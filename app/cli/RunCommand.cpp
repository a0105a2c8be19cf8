#include "RunCommand.h"

#include "Args.h"

#include <algorithm>
#include <exception>
#include <iostream>

namespace md::cli {

int runCommand(const Command& c, const std::vector<std::string>& rest) {
  if (std::find(rest.begin(), rest.end(), "--help") != rest.end()) {
    std::cout << c.usage;
    return kOk;
  }
  try {
    return c.run(rest);
  } catch (const ValueError& e) {
    std::cerr << "motiondiff-cli " << c.name << ": " << e.what() << "\n(motiondiff-cli " << c.name
              << " --help lists every option)\n";
    return kBadArguments;
  } catch (const ArgError& e) {
    std::cerr << "motiondiff-cli " << c.name << ": " << e.what() << "\n\n" << c.usage;
    return kBadArguments;
  } catch (const std::exception& e) {
    std::cerr << "motiondiff-cli " << c.name << ": " << e.what() << "\n";
    return kRefused;
  }
}

}  // namespace md::cli
