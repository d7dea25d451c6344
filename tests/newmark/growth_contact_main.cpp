// Runs the growth-to-contact measurement once and prints it:
//   newmark_growth_measure static|newmark ["extra integrator keys"] [step log CSV] [elements]
#include <cstdio>
#include <cstdlib>
#include <string>

#include "growth_contact.hpp"

int main(int argc, char** argv) {
  const std::string which = argc > 1 ? argv[1] : "newmark";
  const std::string extra = argc > 2 ? argv[2] : "";
  const char* log = argc > 3 && argv[3][0] ? argv[3] : nullptr;
  const int elements = argc > 4 ? std::atoi(argv[4]) : 128;
  const std::string integrator = which == "static" ? std::string(tendril::growth::kStatic) : tendril::growth::newmark(extra);
  const auto c = tendril::growth::first_contact(integrator, elements, log);
  std::printf("%s {%s}: l* = %.6f steps %d rejected %d newton %d factorizations %d (%.3f per step) wall %.2f s\n",
              which.c_str(), extra.c_str(), c.l, c.stats.steps, c.stats.rejected_steps, c.stats.newton_iterations,
              c.stats.factorizations, c.stats.steps ? double(c.stats.factorizations) / c.stats.steps : 0.0, c.wall);
  return c.l > 0 ? 0 : 1;
}
