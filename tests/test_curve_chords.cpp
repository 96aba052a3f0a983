// The curve-chord test of the worst-hex pass (src/blocks/hexing/curve_chords.h), in isolation:
// two hexes side by side whose shared bottom-front edges make a chain of three curve nodes
// a - v - b, put on a curve chosen here (an arc of the unit circle or a straight line), with
// the projection onto that curve written here. Sliding v along the curve lengthens one chord:
// on a tight arc (60 degrees a chord, gap c^2/8R = 13% of c) that takes the chain off the arc
// and is refused; on a line it is harmless and kept; sliding back to the middle is kept.
#include <cmath>
#include <vector>

#include "blocks/hexing/curve_chords.h"

#include "cmocka_cpp.h"  // last: it drops cmocka's fail() macro

using namespace hb;

namespace {

constexpr size_t kA = 0, kV = 1, kB = 8;  // the chain along the hexes' bottom-front edges

struct Chain {
  BlockMeshResult out;
  std::vector<EntityRef> entity;
};

// Hex 0 is nodes 0-7, hex 1 shares its face 1-2-6-5; only the chain's nodes are placed (by
// `at`), the others stay at the origin: the chord test reads nothing else.
Chain chain_at(const Vec3 &a, const Vec3 &v, const Vec3 &b) {
  Chain c;
  c.out.nodes.assign(12, Vec3::Zero());
  c.out.nodes[kA] = a, c.out.nodes[kV] = v, c.out.nodes[kB] = b;
  c.out.hexes = {{{0, 1, 2, 3, 4, 5, 6, 7}}, {{1, 8, 9, 2, 5, 10, 11, 6}}};
  c.entity.assign(12, EntityRef{});
  for (size_t n : {kA, kV, kB}) c.entity[n] = EntityRef{NodeKind::Curve, 0};
  return c;
}

Vec3 on_circle(double angle) { return Vec3(std::cos(angle), std::sin(angle), 0); }

void onto_circle(size_t, Vec3 &x) { x = Vec3(x.x(), x.y(), 0).normalized(); }
void onto_x_axis(size_t, Vec3 &x) { x = Vec3(x.x(), 0, 0); }

void slide_on_a_tight_arc_is_refused(void **) {
  const double chord_angle = M_PI / 3;
  Chain c = chain_at(on_circle(-chord_angle), on_circle(0), on_circle(chord_angle));
  const CurveChords chords(c.out, c.entity, onto_circle, 0.02);
  assert_false(chords.keeps_close(kV, on_circle(0), on_circle(0.3 * chord_angle)));
  // Put v off the middle first: sliding it back shortens the longer chord and is kept.
  assert_true(chords.keeps_close(kV, on_circle(0.3 * chord_angle), on_circle(0.1 * chord_angle)));
  // Staying where it is (a node put back on its own curve) is kept.
  assert_true(chords.keeps_close(kV, on_circle(0), on_circle(0)));
}

void slide_on_a_line_is_kept(void **) {
  Chain c = chain_at(Vec3(-1, 0, 0), Vec3(0, 0, 0), Vec3(1, 0, 0));
  const CurveChords chords(c.out, c.entity, onto_x_axis, 0.02);
  assert_true(chords.keeps_close(kV, Vec3(0, 0, 0), Vec3(0.4, 0, 0)));
}

// A gentle arc (3 degrees a chord: gap under 1% of the chord) is a nearly straight curve: kept.
void slide_on_a_gentle_arc_is_kept(void **) {
  const double chord_angle = M_PI / 60;
  Chain c = chain_at(on_circle(-chord_angle), on_circle(0), on_circle(chord_angle));
  const CurveChords chords(c.out, c.entity, onto_circle, 0.02);
  assert_true(chords.keeps_close(kV, on_circle(0), on_circle(0.3 * chord_angle)));
}

// Only hex edges between nodes of one curve (or to a corner) are chords: with b on another
// curve, v's only chord is a - v, which a slide towards a shortens.
void edge_to_another_curve_is_no_chord(void **) {
  const double chord_angle = M_PI / 3;
  Chain c = chain_at(on_circle(-chord_angle), on_circle(0), on_circle(chord_angle));
  c.entity[kB] = EntityRef{NodeKind::Curve, 1};
  const CurveChords chords(c.out, c.entity, onto_circle, 0.02);
  assert_true(chords.keeps_close(kV, on_circle(0), on_circle(-0.3 * chord_angle)));
  assert_false(chords.keeps_close(kV, on_circle(0), on_circle(0.3 * chord_angle)));
}

}  // namespace

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(slide_on_a_tight_arc_is_refused),
      cmocka_unit_test(slide_on_a_line_is_kept),
      cmocka_unit_test(slide_on_a_gentle_arc_is_kept),
      cmocka_unit_test(edge_to_another_curve_is_no_chord),
  };
  return cmocka_run_group_tests(tests, nullptr, nullptr);
}
