#pragma once
// The field as unlit geometry from FieldGeometry: striped grass, the white markings of the
// real server's field (border, halfway line, centre circle and spot, penalty areas), and the
// goals' translucent nets. The goal frames are lit meshes (scene_instances.h).

#include "render/vertex_batch.h"
#include "soccer/field_geometry.h"

namespace scorpius::render {

// Grass (Space::World triangles), to be drawn first with depth writes.
void appendGrass(const FieldGeometry& field, VertexBatch& batch);
// Markings: quads of the painted width plus a 1.5 px line along each centre line, so distant
// markings never break up into dashes when their width is below a pixel.
void appendMarkings(const FieldGeometry& field, VertexBatch& batch);
// Nets of both goals: translucent panels plus cords every 0.15 m.
void appendNets(const FieldGeometry& field, VertexBatch& batch);

}  // namespace scorpius::render
