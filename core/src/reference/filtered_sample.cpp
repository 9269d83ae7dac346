#include "filtered_sample.hpp"

namespace sombra {
namespace {

using CGAL::Mpzf;

// The certain sign of an interval, or 2 where it holds 0 and other values (or is NaN after an
// overflow), so that only the exact value can tell.
int intervalSign(const Interval& v) {
  if (v.inf() > 0.0) return 1;
  if (v.sup() < 0.0) return -1;
  if (v.inf() == 0.0 && v.sup() == 0.0) return 0;
  return 2;
}

// Collects signs until two are strictly opposite.
struct SignMix {
  bool positive = false, negative = false;
  bool add(int s) {
    positive = positive || s > 0;
    negative = negative || s < 0;
    return positive && negative;
  }
};

}  // namespace

int lightSideSign(const TriangleCorners& t, const glm::vec4& light) {
  const int s = intervalSign(lightSide(Corners<Interval>::of(t), HomogeneousLight<Interval>::of(light)));
  if (s != 2) return s;
  return int(CGAL::sign(lightSide(Corners<Mpzf>::of(t), HomogeneousLight<Mpzf>::of(light))));
}

FilteredSample::FilteredSample(const glm::vec3& camera, const glm::vec3& direction, const TriangleCorners& own,
                               const glm::vec4& light)
    : camera_(camera),
      direction_(direction),
      own_(own),
      light_(light),
      ownIntervals_(Corners<Interval>::of(own)),
      lightIntervals_(HomogeneousLight<Interval>::of(light)),
      terms_(SampleTerms<Interval>::of(camera, direction, ownIntervals_)) {
  alongSign_ = sign([](const auto& s, const auto&, const auto&) { return s.D; });
  if (alongSign_ == 0) return;
  const Interval t = terms_.N / terms_.D;
  point_[0] = terms_.c.x + terms_.d.x * t;
  point_[1] = terms_.c.y + terms_.d.y * t;
  point_[2] = terms_.c.z + terms_.d.z * t;
}

const FilteredSample::Exact& FilteredSample::exact() const {
  if (!exact_) {
    const Corners<Mpzf> own = Corners<Mpzf>::of(own_);
    exact_.emplace(Exact{SampleTerms<Mpzf>::of(camera_, direction_, own), HomogeneousLight<Mpzf>::of(light_), own});
  }
  return *exact_;
}

template <class F>
int FilteredSample::sign(const F& f) const {
  const int s = intervalSign(f(terms_, lightIntervals_, ownIntervals_));
  if (s != 2) return s;
  const Exact& e = exact();
  return int(CGAL::sign(f(e.terms, e.light, e.own)));
}

bool FilteredSample::compared() const {
  // n . (c - a0) = -N: the camera's side; the light's by lightSide() of the own triangle.
  const int camera = -sign([](const auto& s, const auto&, const auto&) { return s.N; });
  const int light = sign([](const auto&, const auto& l, const auto& own) { return lightSide(own, l); });
  return camera != 0 && camera == light;
}

bool FilteredSample::onOwnTriangle() const {
  // In front of the camera: t = N / D > 0.
  if (sign([](const auto& s, const auto&, const auto&) { return s.N; }) != alongSign_) return false;
  SignMix mix;
  for (int i = 0; i < 3; ++i)
    if (mix.add(sign([i](const auto& s, const auto&, const auto& own) {
          return rayEdgeSide(s, own.u[i], own.u[(i + 1) % 3]);
        })))
      return false;
  return true;
}

bool FilteredSample::occludedBy(const TriangleCorners& t, int lightSide) const {
  if (lightSide == 0) return false;
  const auto corners = [&t](const auto& light) { return Corners<std::decay_t<decltype(light.w)>>::of(t); };
  const int sampleSide =
      alongSign_ * sign([&](const auto& s, const auto& l, const auto&) { return scaledSampleSide(corners(l), s); });
  if (sampleSide == 0 || sampleSide == lightSide) return false;
  SignMix mix;
  for (int i = 0; i < 3; ++i)
    if (mix.add(sign([&](const auto& s, const auto& l, const auto&) {
          const auto u = corners(l);
          return edgeSide(s, l, u.u[i], u.u[(i + 1) % 3]);
        })))
      return false;
  return true;
}

}  // namespace sombra
