# The lecture gallery's one colour legend, shared by every lecture scene
# (include: [common/style.yaml]): a colour means the same thing in every figure.
#
#   axis_x, axis_y, axis_z  red, green, blue: the coordinate axes x, y, z (and the
#                           gimbal ring that turns about each), lettered in every
#                           figure; objects of a figure avoid these hues
#   axis_u                  near-black: U, the unit axis a quaternion turns about
#   before                  orange: V, z, the object before the turn (the input)
#   after                   violet: V′ = q V q⁻¹, the object after the turn (the output;
#                           of two ways compared, the right one)
#   parallel                teal: V∥, the part of V along U
#   perpendicular           magenta: V⊥, the part of V across U
#   cross                   brown: U × V
#   ghost                   grey: a mark for comparison (half way, where it would be;
#                           of two ways compared, the other one)
#   inverse                 gold: q̄, q⁻¹ and the second factor of a product
#
# Labels use the same hues, darker (label colours are linear RGB, like materials; the
# colours of <span foreground=...> in label markup are sRGB, as in CSS).
# Not a scene: it has no camera or nodes.
format: 1

# Labels are placed for the 960x540 image each scene's output describes, and scale with
# it: the docs' 640-wide images and check's goldens show the same layout, smaller.
output: {label_units: output}

background: {top: [0.97, 0.97, 0.99], bottom: [0.83, 0.86, 0.9]}

materials:
  floor: {color: [0.92, 0.92, 0.92], color2: [0.84, 0.85, 0.88], pattern: checker, scale: 2}
  axis_x: {color: [0.8, 0.08, 0.06], specular: 0.3}
  axis_y: {color: [0.08, 0.55, 0.12], specular: 0.3}
  axis_z: {color: [0.06, 0.2, 0.85], specular: 0.3}
  axis_u: {color: [0.12, 0.12, 0.16], specular: 0.3}
  before: {color: [0.95, 0.45, 0.03], specular: 0.4}
  after: {color: [0.45, 0.12, 0.75], specular: 0.4}
  parallel: {color: [0.0, 0.5, 0.5], specular: 0.4}
  perpendicular: {color: [0.85, 0.1, 0.5], specular: 0.4}
  cross: {color: [0.5, 0.3, 0.08], specular: 0.4}
  ghost: {color: [0.5, 0.5, 0.53]}
  inverse: {color: [0.85, 0.65, 0.05], specular: 0.4}
  guide: {color: [0.55, 0.55, 0.6]}
