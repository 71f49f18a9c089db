// SPDX-License-Identifier: Apache-2.0
// Ray-traced images of the ABC isosurface itself (the `exact` method of `clay render`,
// thesis Appendix A): the shading, shadows, sampling, AOVs and determinism of renderMesh
// (render/render.h), with hits, normals, colours and components from render/exact_surface.h.
#pragma once

#include "core/scene.h"
#include "render/exact_surface.h"
#include "render/render.h"

namespace clay::render {

/// Renders `scene`'s isosurface F_Wdef = iso as seen by options.camera: Lambert +
/// Blinn-Phong under options.lights with shadow rays against the implicit surface,
/// options.spp stratified samples per pixel (same sample positions as renderMesh), lit on
/// the side facing the camera. Colour = the field-weighted component colour, normal =
/// -grad F (facing the camera), component = the winner. Multithreaded (TBB); bitwise
/// identical for any thread count. Throws ModelError for an invalid camera or options,
/// RefusedError for an image above kMaxRenderPixels. Precondition: scene.validate() passes.
/// `stats`, when given, is overwritten (buildSeconds = building the ExactSurface).
RenderedImage renderExact(const Scene& scene, const RenderOptions& options,
                          RenderStats* stats = nullptr);

/// The same with a surface built beforehand (e.g. for several views of one scene).
RenderedImage renderExact(const ExactSurface& surface, const RenderOptions& options,
                          RenderStats* stats = nullptr);

}  // namespace clay::render
