#pragma once
// Compound shapes: bodies made of several convex pieces — the checks a piece must pass, the Bullet
// btCompoundShape they collide with and the one triangle mesh they are drawn with.

#include <memory>
#include <string>

#include "core/sim/convex_hull.h"
#include "core/sim/shapes.h"

class btCollisionShape;

namespace dojo::sim {

/// Why a shape cannot be a compound's piece ("" when it can): planes and compounds are not
/// pieces; a piece needs volume (every size positive, or at least 4 convex-mesh points that are
/// not coplanar).
std::string compoundPieceProblem(const ShapeSpec& piece);

/// A btCompoundShape of the pieces' collision shapes (it owns them), each placed at its pose
/// relative to the compound's principal frame (principalFrame(), mass_properties.h), which is
/// the frame its rigid body moves in. Throws std::invalid_argument for a bad piece or no piece.
std::unique_ptr<btCollisionShape> makeCompoundShape(const ShapeSpec& shape);

/// A btCompoundShape of the pieces' collision shapes placed at their own poses in the body frame,
/// for a robot link whose frame is its given inertial frame. Throws as makeCompoundShape.
std::unique_ptr<btCollisionShape> makeCompoundShapeInBodyFrame(const ShapeSpec& shape);

/// Every piece's surface as triangles in the body frame: convex meshes as their hulls,
/// primitives as the hulls of points on their surfaces (boxes exact, round shapes faceted).
HullMesh compoundMesh(const ShapeSpec& shape);

}  // namespace dojo::sim
