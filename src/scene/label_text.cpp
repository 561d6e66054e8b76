#include "scene/label_text.hpp"

#include <cmath>
#include <cstdio>

#include "scene/diagnostics.hpp"
#include "scene/node_report.hpp"

namespace quatray {

std::string fixed(double x, int decimals) {
  // Room for %.17f of the largest double: 309 digits, a sign, a point and 17 decimals.
  char text[400];
  std::snprintf(text, sizeof text, "%.*f", decimals, x);
  std::string s = text;
  if (s[0] == '-' && s.find_first_not_of("0.", 1) == std::string::npos) s.erase(0, 1);
  return s;
}

namespace {

class Filler {
 public:
  Filler(const Scene& scene, const std::vector<PosedNode>& posed, const std::vector<double>& slots,
         NonFinite non_finite)
      : scene_(scene), posed_(posed), slots_(slots), non_finite_(non_finite) {}

  void value(const LabelPiece& piece, std::string& out) {
    piece_ = &piece;
    if (piece.query == LabelQuery::None) {
      out += number(piece.expression.evaluate(slots_.data()));
      return;
    }
    const NodeReport r = piece.copy < 0
                             ? node_report(scene_, posed_, piece.node)
                             : copy_report(scene_, posed_, piece.node,
                                           static_cast<std::size_t>(piece.copy), slots_[kSlotTime]);
    switch (piece.query) {
      case LabelQuery::Q:
        out += list({r.world.q.w, r.world.q.x, r.world.q.y, r.world.q.z});
        break;
      case LabelQuery::LocalQ:
        out += list({r.local.q.w, r.local.q.x, r.local.q.y, r.local.q.z});
        break;
      case LabelQuery::Angle:
        out += number(r.world.degrees);
        break;
      case LabelQuery::Axis:
        out += list({r.world.axis.x, r.world.axis.y, r.world.axis.z});
        break;
      case LabelQuery::Euler: {
        const Vec3 e = euler_from_quat(r.world.q, piece.order);
        out +=
            list({degrees_from_radians(e.x), degrees_from_radians(e.y), degrees_from_radians(e.z)});
        break;
      }
      case LabelQuery::Matrix:
        out += matrix(r.world.matrix);
        break;
      case LabelQuery::Pos:
        out += list({r.position.x, r.position.y, r.position.z});
        break;
      case LabelQuery::None:
        break;
    }
  }

 private:
  std::string number(double x) const {
    if (!std::isfinite(x) && non_finite_ == NonFinite::Throw) throw NonFiniteValue{piece_};
    return fixed(x, piece_->decimals);
  }

  std::string list(std::initializer_list<double> values) const {
    std::string out = "[";
    for (double v : values) out += (out.size() > 1 ? ", " : "") + number(v);
    return out + "]";
  }

  /// Three rows on three lines, each written as a vector is: `[a, b, c]` (the contract's
  /// form, unpadded, so that text compares as the spec writes it).
  std::string matrix(const Mat3& m) const {
    std::string out;
    for (int row = 0; row < 3; ++row)
      out += (row ? "\n" : "") + list({m[0][row], m[1][row], m[2][row]});
    return out;
  }

  const Scene& scene_;
  const std::vector<PosedNode>& posed_;
  const std::vector<double>& slots_;
  NonFinite non_finite_;
  const LabelPiece* piece_ = nullptr;
};

}  // namespace

std::string resolve(const LabelTemplate& t, const Scene& scene, const std::vector<PosedNode>& posed,
                    const std::vector<double>& slots, NonFinite non_finite) {
  std::string out;
  Filler filler(scene, posed, slots, non_finite);
  for (const LabelPiece& piece : t.pieces) {
    if (piece.is_value)
      filler.value(piece, out);
    else
      out += piece.literal;
  }
  return out;
}

std::vector<std::string> label_texts(const Scene& scene, const std::vector<PosedNode>& posed,
                                     double time, double fps) {
  std::vector<std::string> texts;
  texts.reserve(scene.labels.size());
  std::vector<double> slots;
  for (std::size_t i = 0; i < scene.labels.size(); ++i) {
    const Label& label = scene.labels[i];
    if (slots.empty() && label.text_template.has_values())
      slots = expression_slots(scene.params, fps, time);
    try {
      texts.push_back(resolve(label.text_template, scene, posed, slots));
    } catch (const NonFiniteValue& e) {
      char at[64];
      std::snprintf(at, sizeof at, " is not finite at t = %g", time);
      throw scene_error_at(
          scene, label.text_loc,
          e.piece->source + " in \"text\" of labels[" + std::to_string(i) + "]" + at);
    }
  }
  return texts;
}

}  // namespace quatray
