#include "Saliency.h"

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <vector>

int main()
{
  // A vertical step edge: the field on it is salient and vertical.
  const int w = 64, h = 64;
  std::vector<float> grey(w * h);
  for (int i = 0; i < w * h; ++i)
    grey[i] = (i % w) >= 32 ? 1.f : 0.f;
  std::vector<float> l1(w * h), l2(w * h), theta(w * h), cs(w * h), js(w * h);
  const monocle::SaliencyMaps maps{ l1.data(), l2.data(), theta.data(), cs.data(), js.data() };
  monocle::ComputeSaliency(grey.data(), w, h, { 0, 0, w, h }, {}, maps);
  int best = 28;
  for (int x = 28; x <= 36; ++x)
    if (cs[32 * w + x] > cs[32 * w + best])
      best = x;
  const float c = cs[32 * w + best], t = theta[32 * w + best];
  std::cout << "core-consumer: CurveSaliency " << c << " Orientation " << t << "\n";
  return c > 0.5f && std::abs(t - 1.5708f) < 0.05f ? EXIT_SUCCESS : EXIT_FAILURE;
}
