// Reading a node's `skin: {joints, method, blend}` (spec: Skins) and resolving its joint
// names once every node is read.
#include "load/loader_context.hpp"

namespace quatray::loading {

void read_skin(Context& cx, NodeDraft& draft, SourceLoc key_loc, const Phrase& where) {
  SkinDraft skin;
  skin.loc = key_loc;
  skin.values_loc = cx.in.loc();
  bool has_joints = false, joints_read = true;
  cx.in.mapping(where, [&](const std::string& key, SourceLoc loc) {
    const Phrase what = in_quotes(key) + " in " + where;
    if (key == "joints") {
      has_joints = true;
      skin.joints_loc = cx.in.loc();
      joints_read = cx.in.sequence(what, [&](std::size_t) {
        const SourceLoc at = cx.in.loc();
        if (auto name = cx.in.string(what + " (a node name)")) skin.joints.push_back({*name, at});
      });
    } else if (key == "method") {
      if (auto m = cx.in.choice<SkinMethod>(
              what,
              {{"linear", SkinMethod::Linear}, {"dual_quaternion", SkinMethod::DualQuaternion}}))
        skin.skin.method = *m;
    } else if (key == "blend") {
      const SourceLoc at = cx.in.loc();
      if (auto b = cx.in.number(what)) {
        if (!(*b >= 0 && *b <= 1))
          cx.diag.error(at, what + " must be in [0, 1] (a fraction of the shorter bone), got " +
                                cx_number(*b));
        else
          skin.skin.blend = *b;
      }
    } else {
      cx.in.unknown_key(key, loc, where, {"joints", "method", "blend"});
    }
  });
  if (!has_joints)
    cx.diag.error(skin.values_loc, where + " needs \"joints\": a list of at least one node name");
  else if (joints_read && skin.joints.empty())
    cx.diag.error(skin.joints_loc, "\"joints\" in " + where + " needs at least one node name");
  draft.skin = std::move(skin);
}

}  // namespace quatray::loading
