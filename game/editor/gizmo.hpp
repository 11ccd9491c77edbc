#pragma once
// The move gizmo's geometry, without ImGui: how far along an axis through the selection a
// cursor's ray points, and so how far a drag from one pixel to another moves the selection
// (the closest point of the ray to the axis, as Unity's handles do), with optional snapping.
#include <optional>
#include <string>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "editor/picking.hpp"
#include "editor/scene_editor.hpp"

namespace game::editor {

// The parameter t of the point origin + t * axis closest to the ray (axis unit length); nullopt
// when the ray runs along the axis.
std::optional<float> along_axis(const Ray& ray, const glm::vec3& origin, const glm::vec3& axis);

// The world axis of a name ("x", "y", "z"); nullopt for others.
std::optional<glm::vec3> axis_named(const std::string& name);

// The rotate handle: the angle (radians, counter-clockwise about `axis`) from where the ray `from`
// meets the plane through `centre` across `axis` to where `to` meets it; nullopt when a ray runs
// along the plane.
std::optional<float> angle_on_plane(const Ray& from, const Ray& to, const glm::vec3& centre, const glm::vec3& axis);

// Turns the selection by `radians` about an axis: world (a world axis, whatever the parents) or
// its own local one (axis index 0, 1, 2). A merged edit of Transform.rotation.
EditResult rotate_selection(SceneEditor& editor, SceneWorld& world, int axis, bool local, float radians);

// Scales the selection's own axis (0, 1, 2) by `factor` (> 0), a merged edit of Transform.scale.
EditResult scale_selection(SceneEditor& editor, int axis, float factor, SceneWorld& world);

// Moves the selection along a world axis by what the cursor's move from `from` to `to` (pixels of
// a view `view_size` large) says, snapped to multiples of `snap` (0: none), as a merged edit of
// Transform.position (its parent's space for a child). Refused without a selection, or for a
// move the axis cannot follow.
EditResult drag_along_axis(SceneEditor& editor, SceneWorld& world, const glm::vec3& axis, glm::vec2 from, glm::vec2 to,
                           glm::vec2 view_size, float snap = 0.0f);

} // namespace game::editor
