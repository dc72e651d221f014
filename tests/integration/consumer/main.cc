#include <cstdio>

#include "framework/core/provenance.h"
#include "framework/core/random.h"

int main() {
  auto rng = rpd::core::DeriveStream(42, "trial/3", "demo");
  std::printf("rpd %s first %llx\n", rpd::core::FrameworkVersion().c_str(),
              static_cast<unsigned long long>(rng()));
  return 0;
}
