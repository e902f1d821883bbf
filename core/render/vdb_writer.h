#pragma once

#include "render/camera.h"
#include "render/particle_view.h"
#include "render/render_settings.h"

#include <QByteArray>
#include <QString>
#include <cstdint>

namespace ks::render {

/// Most voxel visits one frame's splat may make (the sum over the particles of the voxels in their
/// kernels' boxes): bounds a frame's time (~0.2 us a visit with OpenVDB's accessors and the
/// encoding: ~25 s at the limit) and memory (~35 bytes a visit: ~4 GB at the limit, less when
/// particles overlap). A frame beyond it is refused with the voxel size that costs about
/// kRecommendedVolumeVoxelVisits (about 1 s) and the smallest that would fit (issue 29: the
/// message used to recommend only the latter, 22 s and 4 GB for howdy at 320x180).
inline constexpr std::uint64_t kMaxVolumeVoxelVisits = std::uint64_t{1} << 27;
inline constexpr std::uint64_t kRecommendedVolumeVoxelVisits = std::uint64_t{1} << 22;
/// A voxel size must leave at most this many voxels across the camera's view, either way.
inline constexpr double kMaxVolumeVoxelsAcross = 16384.0;
/// Kernels are never narrower than this many voxels (radius), so a particle smaller than a voxel
/// still lands on the voxels around it instead of slipping between their centres.
inline constexpr double kMinKernelVoxels = 1.5;

/// The default voxel edge: one pixel of `camera` (visibleHeight / height scene units).
double defaultVoxelSize(const Camera& camera);

/// Empty when `voxelSize` (scene units) is usable for frames seen through `camera`, else a message
/// naming `option` (finite and > 0, at most kMaxVolumeVoxelsAcross voxels across the view).
QString validateVoxelSize(double voxelSize, const Camera& camera, const QString& option);

/// Empty when encodeVdb would accept the particles at this voxel size (a cheap pass, no grid),
/// else its message: the voxel size that fits when their kernels would visit too many voxels.
QString checkVolumeWork(const ParticleView& particles, const RenderSettings& look, const Camera& camera,
                        double voxelSize);

/// Splats the particles into a fog volume and encodes it as an OpenVDB file with two grids in
/// scene coordinates (y up, z toward the viewer; the transform is a uniform scale by `voxelSize`,
/// voxel (i, j, k) centred at voxelSize * (i, j, k)):
///
/// * `density` (float, class fog volume): each particle of radius
///   `R = max(|size| * sizeMultiplier, minRadiusPx / pixelsPerUnit)` and opacity `a` carries the
///   mass `a * 4/3 pi R^3` (its sphere's volume times its opacity), spread over the voxels whose
///   centres lie within `h = max(R, kMinKernelVoxels * voxelSize)` by the smooth kernel
///   `(1 - d^2/h^2)^3` (zero, with zero slope, at d = h), the weights normalised over those voxels:
///   the sum of density * voxelSize^3 is the particles' total mass, whatever the voxel size, and a
///   particle's density averages `a` over its sphere.
/// * `Cd` (vec3 float, invariant vector): the density-weighted mean linear colour (times the
///   exposure) of the particles in each voxel.
///
/// Particles are splatted in index order on the calling thread, and the file's UUID, which OpenVDB
/// draws at random, is replaced by one derived from the rest of the file: the bytes are a pure
/// function of the particles. Empty with a message in *error when a frame would exceed
/// kMaxVolumeVoxelVisits (naming the voxel size that would fit) or the encoder fails.
QByteArray encodeVdb(const ParticleView& particles, const RenderSettings& look, const Camera& camera,
                     double voxelSize, QString* error = nullptr);

/// The same, written to `path` atomically (see writeFileAtomically).
bool writeVdb(const ParticleView& particles, const RenderSettings& look, const Camera& camera, double voxelSize,
              const QString& path, QString* error = nullptr);

} // namespace ks::render
