#pragma once

#include "render/particle_view.h"

#include <QByteArray>
#include <QString>

namespace ks::render {

/// Particle tables for spreadsheets and scripts: a header row
/// `id,x,y,z,vx,vy,vz,r,g,b,a,size`, then one particle per line. Floats are written in the
/// shortest form that reads back to the same float; colours are linear, as in the engine.
class CsvWriter
{
public:
    static QByteArray headerRow();
    static QByteArray encode(const ParticleView& particles);
    /// Writes atomically; false with a message naming the file on failure.
    static bool write(const ParticleView& particles, const QString& path, QString* error = nullptr);
};

} // namespace ks::render
