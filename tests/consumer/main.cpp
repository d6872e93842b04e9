// Links selfmodel::selfmodel from an install prefix and exercises a little of the public API.
#include <selfmodel/selfmodel.hpp>

#include <cstdio>

int main() {
  selfmodel::Rng rng(42);
  const double u = rng.uniform();
  std::printf("selfmodel %s (%s), uniform %.6f\n", selfmodel::version().c_str(),
              selfmodel::git_revision().c_str(), u);
  return (u >= 0.0 && u < 1.0) ? 0 : 1;
}
