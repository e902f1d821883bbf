# Keyswarm cache importer for Blender 3.4 and later.
#
# File > Import > Keyswarm cache reads a folder written by `keyswarm render --ply` (its
# manifest.json and one binary PLY per frame) and makes one object whose points follow the cache
# frame by frame, with the scene's frame rate and range and Keyswarm's camera.
#
# Blender 3.4's PointCloud object is experimental, so the particles live on a mesh with vertices
# only; a frame-change handler swaps in each frame's PLY, and a Geometry Nodes modifier turns the
# vertices into points of the particle's radius, which Cycles renders as spheres. The PLY files
# are read here by property name, not with Blender's PLY importer, which keeps colours only on
# faces and reads one frame.
#
# Installed by the Keyswarm package as /usr/share/keyswarm/blender/keyswarm_cache.py. Enable it
# with Edit > Preferences > Add-ons > Install..., or for one session with
# `blender --python /usr/share/keyswarm/blender/keyswarm_cache.py`.

import array
import errno
import json
import math
import os
import stat
import sys
from collections import OrderedDict

import bpy
from bpy.app.handlers import persistent
from bpy.props import StringProperty
from bpy_extras.io_utils import ImportHelper
from mathutils import Matrix, Vector

bl_info = {
    "name": "Keyswarm cache",
    "author": "The Keyswarm developers",
    "version": (1, 0, 0),
    "blender": (3, 4, 0),
    "location": "File > Import > Keyswarm cache",
    "description": "Import a Keyswarm particle cache (manifest.json and PLY frames) as animated points",
    "category": "Import-Export",
}

MANIFEST_NAME = "manifest.json"
MANIFEST_FORMAT = "keyswarm-export"
MANIFEST_VERSION = 1

# Custom properties on the imported object: the manifest it follows, and (on its mesh) which PLY
# the vertices hold now, so a handler call for a frame already shown does no work.
PROP_MANIFEST = "keyswarm_manifest"
PROP_SHOWN = "keyswarm_shown_ply"

# The point attribute the material reads the colour from (see make_points_group).
SHADER_COLOR = "keyswarm_color"

# Frames decoded lately, so scrubbing back and forth does not re-read the files.
PLY_CACHE_FRAMES = 16

# What a manifest may say: the ranges Keyswarm writes and reads back (ExportManifest::fromJson,
# Camera::kMaxSide, PlyReader::kMaxVertices). All within Blender's own ranges (frames up to
# 1048574, fps up to 32767), which would otherwise clamp a value without a word.
MAX_FPS = 1000
MAX_FRAME = 1000000
MAX_SIDE = 16384
MAX_PARTICLES = 20000000
MAX_MANIFEST_BYTES = 1 << 30
MAX_PLY_BYTES = 64 * MAX_PARTICLES + 65536

# PLY scalar types -> (array typecode, bytes). Python's array module, not numpy: Debian's Blender
# runs on the system Python, which need not have numpy.
PLY_TYPES = {
    "char": ("b", 1), "int8": ("b", 1), "uchar": ("B", 1), "uint8": ("B", 1),
    "short": ("h", 2), "int16": ("h", 2), "ushort": ("H", 2), "uint16": ("H", 2),
    "int": ("i", 4), "int32": ("i", 4), "uint": ("I", 4), "uint32": ("I", 4),
    "float": ("f", 4), "float32": ("f", 4), "double": ("d", 8), "float64": ("d", 8),
}


class CacheError(Exception):
    """A manifest or PLY file that cannot be used; the message names the file."""


# ---------------------------------------------------------------------------------------------
# Reading the cache


def srgb_to_linear(byte):
    """8-bit sRGB -> linear, the IEC 61966-2-1 curve (for PLY files without linear_* floats)."""
    c = byte / 255.0
    return c / 12.92 if c <= 0.04045 else ((c + 0.055) / 1.055) ** 2.4


SRGB_TO_LINEAR = [srgb_to_linear(b) for b in range(256)]


def interleave(columns):
    """[x...], [y...], [z...] -> x y z x y z ... as one float32 array (the layout foreach_set takes)."""
    out = array.array("f", bytes(4 * len(columns) * len(columns[0])))
    for k, column in enumerate(columns):
        out[k::len(columns)] = column
    return out


def file_kind(mode):
    """What a file that is not a regular one is, for "not a regular file (...)"."""
    if stat.S_ISDIR(mode):
        return "a directory"
    if stat.S_ISFIFO(mode):
        return "a FIFO"
    if stat.S_ISCHR(mode) or stat.S_ISBLK(mode):
        return "a device"
    if stat.S_ISSOCK(mode):
        return "a socket"
    return "not a plain file"


def resolve_entry(folder, name, listed_in=None):
    """folder/name, checked as a cache entry: it exists, resolves (links followed) to a place inside
    the folder, and is a regular file. Returns (path as shown, resolved path, size). Nothing about
    a link's target is said: a cache must not tell what lies outside it. A FIFO or a device would
    block a reader for ever."""
    path = os.path.join(folder, name)
    where = " (listed in %s)" % listed_in if listed_in else ""
    if not os.path.exists(path):
        raise CacheError("%s: no such file%s" % (path, where))
    root = os.path.realpath(folder)
    resolved = os.path.realpath(path)
    try:
        inside = resolved != root and os.path.commonpath([root, resolved]) == root
    except ValueError:  # another drive (Windows)
        inside = False
    if not inside:
        raise CacheError("%s: leads outside the cache folder (a symbolic link); refused%s" % (path, where))
    try:
        st = os.stat(resolved)
    except OSError as e:
        raise CacheError("%s: cannot read (%s)%s" % (path, e.strerror, where))
    if not stat.S_ISREG(st.st_mode):
        raise CacheError("%s: not a regular file (%s)%s" % (path, file_kind(st.st_mode), where))
    return path, resolved, st.st_size


def read_entry(folder, name, limit, listed_in=None):
    """The bytes of a cache entry (see resolve_entry), opened without following a link and without
    blocking, and checked again once open, so a file swapped for a FIFO or a link after the check
    is refused too."""
    path, resolved, _ = resolve_entry(folder, name, listed_in)
    where = " (listed in %s)" % listed_in if listed_in else ""
    flags = os.O_RDONLY | getattr(os, "O_NONBLOCK", 0) | getattr(os, "O_NOFOLLOW", 0) | getattr(os, "O_BINARY", 0)
    try:
        fd = os.open(resolved, flags)
    except OSError as e:
        if e.errno == errno.ELOOP:
            raise CacheError("%s: leads outside the cache folder (a symbolic link); refused%s" % (path, where))
        raise CacheError("%s: cannot read (%s)%s" % (path, e.strerror, where))
    with os.fdopen(fd, "rb") as f:
        st = os.fstat(f.fileno())
        if not stat.S_ISREG(st.st_mode):
            raise CacheError("%s: not a regular file (%s)%s" % (path, file_kind(st.st_mode), where))
        if st.st_size > limit:
            raise CacheError("%s: %d bytes, more than a cache file may hold (%d)%s"
                             % (path, st.st_size, limit, where))
        try:
            return path, f.read(limit + 1)
        except OSError as e:
            raise CacheError("%s: cannot read (%s)%s" % (path, e.strerror, where))


def read_ply(folder, name, listed_in=None):
    """The particles of one binary PLY frame, keyed by attribute name: `position`, `color`
    (linear RGB and opacity) and `velocity` interleaved, `size`, `opacity` and `id` per particle.

    Properties are found by name, so files with extra or reordered properties read as well; the
    exact floats Keyswarm writes (size, opacity, linear_red/green/blue) are preferred over the
    8-bit colour, which is only the fallback."""
    path, data = read_entry(folder, name, MAX_PLY_BYTES, listed_in)
    end = data.find(b"end_header\n")
    if not data.startswith(b"ply\n") or end < 0:
        raise CacheError("%s: not a PLY file (no 'ply' ... 'end_header' header)" % path)
    header = data[:end].decode("ascii", "replace").splitlines()
    body_start = end + len(b"end_header\n")

    byte_order = None
    elements = []  # (name, count, [(property, typecode, bytes)])
    for number, line in enumerate(header[1:], start=2):
        words = line.split()
        if not words or words[0] in ("comment", "obj_info"):
            continue
        if words[0] == "format":
            if len(words) != 3 or words[1] not in ("binary_little_endian", "binary_big_endian"):
                raise CacheError("%s: header line %d: only binary PLY is supported, not '%s'"
                                 % (path, number, line))
            byte_order = "little" if words[1] == "binary_little_endian" else "big"
        elif words[0] == "element" and len(words) == 3 and words[2].isdigit():
            if not elements and int(words[2]) > MAX_PARTICLES:
                raise CacheError("%s: header line %d: %s vertices, more than %d" % (path, number, words[2], MAX_PARTICLES))
            elements.append((words[1], int(words[2]), []))
        elif words[0] == "property" and len(elements) > 1:
            continue  # elements after the vertices (faces, edges) are never read
        elif words[0] == "property" and elements:
            if len(words) != 3 or words[1] not in PLY_TYPES:
                raise CacheError("%s: header line %d: unsupported vertex property '%s'"
                                 % (path, number, line))
            elements[-1][2].append((words[2],) + PLY_TYPES[words[1]])
        else:
            raise CacheError("%s: header line %d: cannot parse '%s'" % (path, number, line))
    if byte_order is None:
        raise CacheError("%s: the header has no 'format' line" % path)
    if not elements or elements[0][0] != "vertex":
        raise CacheError("%s: the first element is not 'vertex'" % path)
    _, count, properties = elements[0]
    offsets, stride = {}, 0
    for name, typecode, size in properties:
        if name in offsets:
            raise CacheError("%s: the vertex property '%s' is listed twice" % (path, name))
        offsets[name] = (stride, typecode, size)
        stride += size
    for required in ("x", "y", "z"):
        if required not in offsets:
            raise CacheError("%s: the vertices have no '%s' property" % (path, required))
    if len(data) - body_start < count * stride:
        raise CacheError("%s: truncated: %d vertices need %d bytes after the header, the file has %d"
                         % (path, count, count * stride, len(data) - body_start))
    body_end = body_start + count * stride

    def column(name):
        """One property of every vertex, gathered from the records with strided byte slices."""
        offset, typecode, size = offsets[name]
        raw = bytearray(count * size)
        for k in range(size):
            raw[k::size] = data[body_start + offset + k:body_end:stride]
        values = array.array(typecode, bytes(raw))
        if size > 1 and byte_order != sys.byteorder:
            values.byteswap()
        return values

    def floats(name, default):
        if name not in offsets:
            return array.array("f", [default]) * count
        values = column(name)
        return values if values.typecode == "f" else array.array("f", values)

    ones = array.array("f", [1.0]) * count
    if all(n in offsets for n in ("linear_red", "linear_green", "linear_blue")):
        rgb = [floats(n, 1.0) for n in ("linear_red", "linear_green", "linear_blue")]
    elif all(n in offsets for n in ("red", "green", "blue")):
        rgb = [array.array("f", (SRGB_TO_LINEAR[b] for b in column(n))) for n in ("red", "green", "blue")]
    else:
        rgb = [ones] * 3
    if "opacity" in offsets:
        opacity = floats("opacity", 1.0)
    elif "alpha" in offsets:
        opacity = array.array("f", (b / 255.0 for b in column("alpha")))
    else:
        opacity = ones
    ids = column("id") if "id" in offsets else array.array("i", range(count))
    return {
        "position": interleave([floats("x", 0.0), floats("y", 0.0), floats("z", 0.0)]),
        "color": interleave(rgb + [opacity]),
        "size": floats("size", 0.01),
        "opacity": opacity,
        "velocity": interleave([floats("vx", 0.0), floats("vy", 0.0), floats("vz", 0.0)]),
        "id": ids if ids.typecode == "i" else array.array("i", ids),
    }


def manifest_path_for(path):
    """manifest.json inside a folder, or the path itself when it names the file."""
    path = bpy.path.abspath(path)
    if os.path.isdir(path):
        return os.path.join(path, MANIFEST_NAME)
    return path


def is_integer(value):
    return isinstance(value, int) and not isinstance(value, bool)


def is_number(value):
    return isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value)


def check_view3d(view, where):
    """A 3D camera of the manifest (camera.view3d, frames[].view3d): eye, target, up, projection,
    vertical field of view in degrees, orthographic height."""
    if not isinstance(view, dict):
        raise CacheError("%s: must be an object" % where)
    for key in ("position", "target", "up"):
        value = view.get(key)
        if not isinstance(value, list) or len(value) != 3 or not all(is_number(x) for x in value):
            raise CacheError("%s.%s: must be three numbers" % (where, key))
    if view.get("projection") not in ("perspective", "orthographic"):
        raise CacheError("%s.projection: must be perspective or orthographic" % where)
    if not is_number(view.get("fov")) or not 0.0 < view["fov"] < 180.0:
        raise CacheError("%s.fov: must lie in (0, 180) degrees" % where)
    if not is_number(view.get("orthoHeight")) or view["orthoHeight"] <= 0.0:
        raise CacheError("%s.orthoHeight: must be positive" % where)
    forward = Vector(view["target"]) - Vector(view["position"])
    if forward.length == 0.0 or forward.normalized().cross(Vector(view["up"])).length <= 1e-6:
        raise CacheError("%s: the eye must differ from the target, and up must not be parallel to the "
                         "view direction" % where)


def check_integer(value, where, low, high):
    if not is_integer(value) or not low <= value <= high:
        raise CacheError("%s: must be an integer in %d..%d" % (where, low, high))


def check_string(manifest, key, where):
    if key in manifest and not isinstance(manifest[key], str):
        raise CacheError("%s%s: must be a string" % (where, key))


def check_file_name(entry, key, where):
    """A file key of a frame entry: absent, or a plain non-empty name inside the cache folder."""
    if key not in entry:
        return None
    name = entry[key]
    if not isinstance(name, str) or name in ("", ".", "..") or "/" in name or "\\" in name or \
            any(ord(c) < 0x20 for c in name):
        raise CacheError("%s%s: must be a plain file name inside the cache folder" % (where, key))
    return name


def check_look(look, where):
    """The manifest's `render` object, as RenderSettings::validate checks it."""
    if not isinstance(look, dict):
        raise CacheError("%s: must be an object" % where)
    background = look.get("background")
    if not isinstance(background, list) or len(background) != 4 or \
            not all(is_number(c) and 0.0 <= c <= 1.0 for c in background):
        raise CacheError("%s.background: must be 4 numbers in [0, 1] (linear RGBA)" % where)
    if look.get("blend") not in ("additive", "alpha"):
        raise CacheError("%s.blend: expected \"additive\" or \"alpha\"" % where)
    for key, low, high in (("softness", 0.0, 1.0), ("exposure", 0.0, math.inf),
                           ("sizeMultiplier", 0.0, math.inf), ("minRadiusPx", 0.0, 1024.0)):
        value = look.get(key)
        if not is_number(value) or not low <= value <= high:
            raise CacheError("%s.%s: must be a number in [%g, %g]" % (where, key, low, high))


def check_manifest(manifest, path):
    """The whole manifest, before anything is made in Blender: every value the importer uses has
    the type and range Keyswarm writes, so a bad one is one CacheError, not a traceback half-way
    through building the scene."""
    where = "%s: " % path
    if not isinstance(manifest, dict):
        raise CacheError("%s: not a JSON object but %s (an export manifest is one object with "
                         "\"format\": \"%s\")" % (path, "an array" if isinstance(manifest, list)
                                                    else "a single value", MANIFEST_FORMAT))
    if manifest.get("format") != MANIFEST_FORMAT:
        raise CacheError("%sformat: expected \"%s\"" % (where, MANIFEST_FORMAT))
    if not is_integer(manifest.get("version")) or manifest["version"] != MANIFEST_VERSION:
        raise CacheError("%sversion: expected %d" % (where, MANIFEST_VERSION))
    for key in ("generator", "scene", "sceneHash", "video", "stopReason"):
        check_string(manifest, key, where)
    check_integer(manifest.get("fps"), where + "fps", 1, MAX_FPS)
    for key in ("width", "height"):
        check_integer(manifest.get(key), where + key, 1, MAX_SIDE)
    for key in ("firstFrame", "lastFrame", "stoppedAtFrame"):
        if key in manifest:
            check_integer(manifest[key], where + key, 0, MAX_FRAME)
    if "particleCount" in manifest:
        check_integer(manifest["particleCount"], where + "particleCount", 0, MAX_PARTICLES)
    if "complete" in manifest and not isinstance(manifest["complete"], bool):
        raise CacheError("%scomplete: must be true or false" % where)
    if "voxelSize" in manifest and (not is_number(manifest["voxelSize"]) or manifest["voxelSize"] <= 0):
        raise CacheError("%svoxelSize: must be a positive number" % where)
    keyframes = manifest.get("keyframes", [])
    if not isinstance(keyframes, list):
        raise CacheError("%skeyframes: must be a list" % where)
    for i, key in enumerate(keyframes):
        at = "%skeyframes[%d]" % (where, i)
        if not isinstance(key, dict):
            raise CacheError("%s: must be an object" % at)
        for name in ("id", "name", "kind"):
            check_string(key, name, at + ".")
        for name in ("activationFrame", "arrivalFrame"):
            if not is_integer(key.get(name)):
                raise CacheError("%s.%s: must be an integer" % (at, name))
    frames = manifest.get("frames")
    if not isinstance(frames, list):
        raise CacheError("%sframes: must be a list" % where)
    plys, counts = {}, {}
    for i, entry in enumerate(frames):
        at = "%sframes[%d]" % (where, i)
        if not isinstance(entry, dict):
            raise CacheError("%s: must be an object" % at)
        check_integer(entry.get("frame"), at + ".frame", 0, MAX_FRAME)
        check_integer(entry.get("particleCount"), at + ".particleCount", 0, MAX_PARTICLES)
        for key in ("png", "csv", "exr", "vdb"):
            check_file_name(entry, key, at + ".")
        if "view3d" in entry:
            check_view3d(entry["view3d"], at + ".view3d")
        name = check_file_name(entry, "ply", at + ".")
        if name is None:
            continue
        if entry["frame"] in plys:
            raise CacheError("%s.frame: frame %d is listed twice" % (at, entry["frame"]))
        if name in counts and counts[name] != entry["particleCount"]:
            raise CacheError("%s.particleCount: %s is listed with another count before" % (at, name))
        plys[entry["frame"]] = name
        counts[name] = entry["particleCount"]
    if not plys:
        raise CacheError("%s: lists no PLY files (render with --ply to write a particle cache)" % path)
    camera = manifest.get("camera")
    if camera is not None:
        if not isinstance(camera, dict):
            raise CacheError("%scamera: must be an object" % where)
        for key in ("centerX", "centerY", "visibleHeight"):
            if not is_number(camera.get(key)):
                raise CacheError("%scamera.%s: must be a number" % (where, key))
        if camera["visibleHeight"] <= 0:
            raise CacheError("%scamera.visibleHeight: must be positive" % where)
        for key in ("width", "height"):
            check_integer(camera.get(key), where + "camera." + key, 1, MAX_SIDE)
        if "view3d" in camera:
            check_view3d(camera["view3d"], "%scamera.view3d" % where)
    if "view3d" in (camera or {}) or any("view3d" in e for e in frames):
        if camera is None or "view3d" not in camera:
            raise CacheError("%sframes: a camera move (frames[].view3d) needs camera.view3d" % where)
    if "render" in manifest:
        check_look(manifest["render"], where + "render")
    return plys, counts


def read_manifest(path):
    """The manifest as a dict, checked whole (check_manifest), with what the importer needs: the
    frames and their PLYs."""
    folder, name = os.path.split(path)
    if not os.path.exists(path):
        raise CacheError("%s: no such file (a Keyswarm cache folder holds manifest.json; write one "
                         "with `keyswarm render FILE -o DIR --ply`)" % path)
    _, data = read_entry(folder or os.curdir, name, MAX_MANIFEST_BYTES)
    try:
        manifest = json.loads(data.decode("utf-8"))
    except (ValueError, UnicodeDecodeError, RecursionError) as e:
        raise CacheError("%s: not valid JSON (%s)" % (path, e))
    plys, counts = check_manifest(manifest, path)
    manifest["_plys"] = plys
    manifest["_counts"] = counts
    manifest["_folder"] = folder
    return manifest


class CacheReader:
    """Manifests and decoded frames, remembered by path and modification time, so a cache that is
    re-rendered in place is read again."""

    def __init__(self):
        self.manifests = {}
        self.frames = OrderedDict()

    @staticmethod
    def stamp(path):
        st = os.stat(path)
        return (st.st_mtime_ns, st.st_size)

    def manifest(self, path):
        try:
            stamp = self.stamp(path)
        except OSError:
            return read_manifest(path)
        known = self.manifests.get(path)
        if known is None or known[0] != stamp:
            known = (stamp, read_manifest(path))
            self.manifests[path] = known
        return known[1]

    def frame(self, folder, name, listed_in=None):
        path, resolved, _ = resolve_entry(folder, name, listed_in)
        try:
            key = (resolved,) + self.stamp(resolved)
        except OSError as e:
            raise CacheError("%s: cannot read (%s)" % (path, e.strerror))
        if key in self.frames:
            self.frames.move_to_end(key)
            return self.frames[key]
        particles = read_ply(folder, name, listed_in)
        self.frames[key] = particles
        while len(self.frames) > PLY_CACHE_FRAMES:
            self.frames.popitem(last=False)
        return particles


READER = CacheReader()


def ply_for_frame(manifest, frame):
    """The PLY shown at `frame`: its own, else the last cached frame before it (the first one
    before the cache starts), so the points hold still outside the cached range."""
    plys = manifest["_plys"]
    if frame in plys:
        return plys[frame]
    earlier = [f for f in plys if f <= frame]
    return plys[max(earlier)] if earlier else plys[min(plys)]


# ---------------------------------------------------------------------------------------------
# The object, its attributes and its frame-by-frame update

ATTRIBUTES = (
    # (name, Blender type, foreach field)
    ("color", "FLOAT_COLOR", "color"),
    ("size", "FLOAT", "value"),
    ("opacity", "FLOAT", "value"),
    ("velocity", "FLOAT_VECTOR", "vector"),
    ("id", "INT", "value"),
)


def set_mesh_particles(mesh, particles, shown):
    """Replaces the mesh's vertices and point attributes with one frame's particles."""
    count = len(particles["size"])
    mesh.clear_geometry()
    mesh.vertices.add(count)
    mesh.vertices.foreach_set("co", particles["position"])
    for name, kind, field in ATTRIBUTES:
        attribute = mesh.attributes.get(name) or mesh.attributes.new(name, kind, "POINT")
        attribute.data.foreach_set(field, particles[name])
    mesh[PROP_SHOWN] = shown
    mesh.update()


def update_object(obj, frame):
    """Shows the cache frame for `frame` on `obj`; raises CacheError when it cannot be read."""
    manifest_path = bpy.path.abspath(obj[PROP_MANIFEST])
    manifest = READER.manifest(manifest_path)
    name = ply_for_frame(manifest, frame)
    path = os.path.join(manifest["_folder"], name)
    shown = "%s@%d" % (path, os.stat(path).st_mtime_ns) if os.path.exists(path) else path
    if obj.data.get(PROP_SHOWN) == shown:
        return
    particles = READER.frame(manifest["_folder"], name, manifest_path)
    if len(particles["size"]) != manifest["_counts"][name]:
        raise CacheError("%s: %d particles, but the manifest lists %d" %
                         (path, len(particles["size"]), manifest["_counts"][name]))
    set_mesh_particles(obj.data, particles, shown)


def cache_objects(scene):
    return [o for o in scene.objects if o.type == "MESH" and PROP_MANIFEST in o]


@persistent
def on_frame_change(scene, depsgraph=None):
    for obj in cache_objects(scene):
        try:
            update_object(obj, scene.frame_current)
        except (CacheError, OSError) as e:
            # No operator to report to while playing: say it on the console and show no points
            # rather than a stale frame.
            print("Keyswarm cache: %s: %s" % (obj.name, e))
            obj.data.clear_geometry()
            obj.data[PROP_SHOWN] = ""


@persistent
def on_load(_file):
    """After a .blend is opened, its cache objects show the current frame from the files."""
    ensure_handlers()
    for scene in bpy.data.scenes:
        on_frame_change(scene)


def ensure_handlers():
    if on_frame_change not in bpy.app.handlers.frame_change_post:
        bpy.app.handlers.frame_change_post.append(on_frame_change)
    if on_load not in bpy.app.handlers.load_post:
        bpy.app.handlers.load_post.append(on_load)


# ---------------------------------------------------------------------------------------------
# The ready look: points of the particle's radius and colour, and Keyswarm's camera


def enabled_output(node):
    return next(s for s in node.outputs if s.enabled)


def new_group_socket(group, in_out, socket_type, name):
    if hasattr(group, "interface"):  # Blender 4.0 and later
        return group.interface.new_socket(name, in_out=in_out, socket_type=socket_type)
    sockets = group.inputs if in_out == "INPUT" else group.outputs
    return sockets.new(socket_type, name)


def group_input_identifier(group, name):
    """The key a Geometry Nodes modifier stores the group input `name` under."""
    if hasattr(group, "interface"):
        return group.interface.items_tree[name].identifier
    return group.inputs[name].identifier


def make_points_group(name, material):
    """Geometry Nodes: vertices -> points with radius = size * Radius Scale, with the material.
    Mesh to Points carries the point attributes over; the colour is stored once more under
    SHADER_COLOR for the material, because Cycles 3.4 does not hand a point-cloud attribute
    named `color` to shaders."""
    group = bpy.data.node_groups.new(name, "GeometryNodeTree")
    new_group_socket(group, "INPUT", "NodeSocketGeometry", "Geometry")
    scale_socket = new_group_socket(group, "INPUT", "NodeSocketFloat", "Radius Scale")
    scale_socket.default_value = 1.0
    scale_socket.min_value = 0.0
    new_group_socket(group, "OUTPUT", "NodeSocketGeometry", "Geometry")
    nodes, links = group.nodes, group.links
    group_in = nodes.new("NodeGroupInput")
    group_out = nodes.new("NodeGroupOutput")
    size = nodes.new("GeometryNodeInputNamedAttribute")
    size.data_type = "FLOAT"
    size.inputs["Name"].default_value = "size"
    radius = nodes.new("ShaderNodeMath")
    radius.operation = "MULTIPLY"
    to_points = nodes.new("GeometryNodeMeshToPoints")
    to_points.mode = "VERTICES"
    color = nodes.new("GeometryNodeInputNamedAttribute")
    color.data_type = "FLOAT_COLOR"
    color.inputs["Name"].default_value = "color"
    store = nodes.new("GeometryNodeStoreNamedAttribute")
    store.data_type = "FLOAT_COLOR"
    store.domain = "POINT"
    store.inputs["Name"].default_value = SHADER_COLOR
    set_material = nodes.new("GeometryNodeSetMaterial")
    set_material.inputs["Material"].default_value = material
    links.new(enabled_output(size), radius.inputs[0])
    links.new(group_in.outputs["Radius Scale"], radius.inputs[1])
    links.new(group_in.outputs["Geometry"], to_points.inputs["Mesh"])
    links.new(radius.outputs[0], to_points.inputs["Radius"])
    links.new(to_points.outputs["Points"], store.inputs["Geometry"])
    links.new(enabled_output(color), next(s for s in store.inputs if s.name == "Value" and s.enabled))
    links.new(store.outputs["Geometry"], set_material.inputs["Geometry"])
    links.new(set_material.outputs["Geometry"], group_out.inputs["Geometry"])
    for x, node in enumerate((group_in, size, radius, to_points, store, set_material, group_out)):
        node.location = (200 * x, 0)
    color.location = (600, -200)
    return group


def make_material(name, blend, exposure):
    """Emissive particles like Keyswarm's sprites: the colour (linear RGB, alpha = opacity) glows
    with the exposure. Additive: each point adds opacity x colour over what is behind it;
    alpha: each point covers what is behind it by its opacity. Back faces are transparent, so a
    sphere counts once."""
    material = bpy.data.materials.new(name)
    material.use_nodes = True
    material.blend_method = "BLEND"
    nodes, links = material.node_tree.nodes, material.node_tree.links
    nodes.clear()
    attribute = nodes.new("ShaderNodeAttribute")
    attribute.attribute_type = "GEOMETRY"
    attribute.attribute_name = SHADER_COLOR
    emission = nodes.new("ShaderNodeEmission")
    transparent = nodes.new("ShaderNodeBsdfTransparent")
    geometry = nodes.new("ShaderNodeNewGeometry")
    face = nodes.new("ShaderNodeMixShader")
    output = nodes.new("ShaderNodeOutputMaterial")
    links.new(attribute.outputs["Color"], emission.inputs["Color"])
    if blend == "alpha":
        emission.inputs["Strength"].default_value = exposure
        particle = nodes.new("ShaderNodeMixShader")
        links.new(attribute.outputs["Alpha"], particle.inputs["Fac"])
        links.new(transparent.outputs["BSDF"], particle.inputs[1])
        links.new(emission.outputs["Emission"], particle.inputs[2])
    else:
        strength = nodes.new("ShaderNodeMath")
        strength.operation = "MULTIPLY"
        strength.inputs[1].default_value = exposure
        links.new(attribute.outputs["Alpha"], strength.inputs[0])
        links.new(strength.outputs[0], emission.inputs["Strength"])
        particle = nodes.new("ShaderNodeAddShader")
        links.new(transparent.outputs["BSDF"], particle.inputs[0])
        links.new(emission.outputs["Emission"], particle.inputs[1])
    links.new(geometry.outputs["Backfacing"], face.inputs["Fac"])
    links.new(particle.outputs[0], face.inputs[1])
    links.new(transparent.outputs["BSDF"], face.inputs[2])
    links.new(face.outputs["Shader"], output.inputs["Surface"])
    for x, node in enumerate((attribute, emission, particle, face, output)):
        node.location = (220 * x, 0)
    transparent.location = (440, -220)
    geometry.location = (440, 220)
    return material


def keyswarm_camera(manifest):
    """The manifest's camera, or the default Keyswarm view for manifests written before it."""
    camera = manifest.get("camera")
    if camera is None:
        return {"centerX": 0.0, "centerY": 0.0, "visibleHeight": 2.0,
                "width": manifest["width"], "height": manifest["height"]}
    return camera


def make_camera(name, camera):
    """Keyswarm's view as an orthographic camera over the xy plane, looking down -z with +y up
    (Blender's unrotated camera), `visibleHeight` units tall. The camera stands far above any
    particle so that the whole cloud is in front of it."""
    data = bpy.data.cameras.new(name)
    data.type = "ORTHO"
    data.sensor_fit = "VERTICAL"
    data.ortho_scale = camera["visibleHeight"]
    distance = 50.0 * camera["visibleHeight"]
    data.clip_start = distance * 1e-4
    data.clip_end = 2.0 * distance
    obj = bpy.data.objects.new(name, data)
    obj.location = (camera["centerX"], camera["centerY"], distance)
    return obj


def view_matrix(view):
    """The world matrix of a Blender camera (looking down its local -z, +y up) at a Keyswarm 3D
    camera's eye, turned to its target with its up: camera right is image right, as in Keyswarm."""
    eye = Vector(view["position"])
    forward = (Vector(view["target"]) - eye).normalized()
    right = forward.cross(Vector(view["up"])).normalized()
    up = right.cross(forward)
    matrix = Matrix((right, up, -forward)).transposed().to_4x4()
    matrix.translation = eye
    return matrix


def make_view3d_camera(name, manifest):
    """Keyswarm's 3D camera (camera.view3d): perspective with its vertical field of view, or
    orthographic `orthoHeight` tall. A camera move (frames[].view3d, written for a document with
    camera keys) becomes a key on every cached frame, linear between them, so each frame is exactly
    Keyswarm's camera of that frame."""
    base = manifest["camera"]["view3d"]
    data = bpy.data.cameras.new(name)
    data.type = "PERSP" if base["projection"] == "perspective" else "ORTHO"
    data.sensor_fit = "VERTICAL"
    obj = bpy.data.objects.new(name, data)
    obj.rotation_mode = "QUATERNION"
    keyed = sorted(((e["frame"], e["view3d"]) for e in manifest["frames"] if "view3d" in e),
                   key=lambda frame_and_view: frame_and_view[0])
    views = [view for _, view in keyed] or [base]
    distances = [(Vector(v["target"]) - Vector(v["position"])).length for v in views]
    # Keyswarm draws nothing nearer than a thousandth of the eye-to-target distance.
    data.clip_start = 1e-3 * min(distances)
    data.clip_end = 1e4 * max(distances)

    def apply(view):
        obj.matrix_world = view_matrix(view)
        data.angle_y = math.radians(view["fov"])
        data.ortho_scale = view["orthoHeight"]

    previous = None
    for frame, view in keyed:
        apply(view)
        if previous is not None:
            obj.rotation_quaternion.make_compatible(previous)
        previous = obj.rotation_quaternion.copy()
        for path in ("location", "rotation_quaternion"):
            obj.keyframe_insert(path, frame=frame)
        for path in ("lens", "ortho_scale"):
            data.keyframe_insert(path, frame=frame)
    if not keyed:
        apply(base)
    for owner in (obj, data):
        if owner.animation_data and owner.animation_data.action:
            for curve in owner.animation_data.action.fcurves:
                for point in curve.keyframe_points:
                    point.interpolation = "LINEAR"
    return obj


def set_up_scene(scene, manifest, camera_object):
    camera = keyswarm_camera(manifest)
    scene.render.fps = manifest["fps"]
    scene.render.fps_base = 1.0
    plys = manifest["_plys"]
    scene.frame_start = min(plys)
    scene.frame_end = max(plys)
    scene.render.resolution_x = int(camera["width"])
    scene.render.resolution_y = int(camera["height"])
    scene.render.resolution_percentage = 100
    scene.render.pixel_aspect_x = scene.render.pixel_aspect_y = 1.0
    scene.camera = camera_object
    # The frame handler edits the mesh: keep the interface from touching it during a render.
    scene.render.use_lock_interface = True
    scene.render.engine = "CYCLES"
    # Some builds (Debian's among them) have Cycles without OpenImageDenoise, and a render with
    # the default denoiser on then fails.
    try:
        import _cycles
        if not _cycles.with_openimagedenoise:
            scene.cycles.use_denoising = False
    except ImportError:
        pass
    # Dense smoke overlaps many transparent points along one ray.
    scene.cycles.transparent_max_bounces = max(scene.cycles.transparent_max_bounces, 256)
    # Keyswarm's frames are plain sRGB of linear colours: the Standard view matches them.
    scene.view_settings.view_transform = "Standard"
    look = manifest.get("render") or {}
    background = look.get("background", [0.0, 0.0, 0.0, 1.0])
    if scene.world is None:
        scene.world = bpy.data.worlds.new("Keyswarm background")
    scene.world.use_nodes = True
    world_background = scene.world.node_tree.nodes.get("Background")
    if world_background is not None:
        world_background.inputs["Color"].default_value = tuple(background[:3]) + (1.0,)
        world_background.inputs["Strength"].default_value = 1.0
    scene.render.film_transparent = background[3] < 1.0


def remove_blocks(blocks):
    """Removes the datablocks an import made before it failed, newest first: (collection, block)."""
    for collection, block in reversed(blocks):
        collection.remove(block)


def import_cache(context, path):
    """Builds the cache object, its look and the camera; returns the object. Everything that can
    be wrong with the cache (the whole manifest, every PLY file's place and kind, the first frame's
    contents) is found before the scene is touched: a refused cache adds nothing and changes no
    frame range, frame rate or camera."""
    manifest_path = manifest_path_for(path)
    manifest = READER.manifest(manifest_path)
    folder = manifest["_folder"]
    for frame, name in sorted(manifest["_plys"].items()):
        resolve_entry(folder, name, "%s for frame %d" % (manifest_path, frame))
    scene = context.scene
    plys = manifest["_plys"]
    start = scene.frame_current
    first = start if min(plys) <= start <= max(plys) else min(plys)
    name = ply_for_frame(manifest, first)
    particles = READER.frame(folder, name, manifest_path)
    if len(particles["size"]) != manifest["_counts"][name]:
        raise CacheError("%s: %d particles, but the manifest lists %d" %
                         (os.path.join(folder, name), len(particles["size"]), manifest["_counts"][name]))
    title = os.path.splitext(manifest.get("scene") or "")[0] or "Keyswarm"
    look = manifest.get("render") or {}
    created = []
    try:
        mesh = bpy.data.meshes.new(title + " particles")
        created.append((bpy.data.meshes, mesh))
        obj = bpy.data.objects.new(title + " particles", mesh)
        created.append((bpy.data.objects, obj))
        obj[PROP_MANIFEST] = manifest_path
        update_object(obj, first)
        material = make_material(title + " particles", look.get("blend", "additive"),
                                 float(look.get("exposure", 1.0)))
        created.append((bpy.data.materials, material))
        modifier = obj.modifiers.new("Keyswarm points", "NODES")
        modifier.node_group = make_points_group(title + " points", material)
        created.append((bpy.data.node_groups, modifier.node_group))
        modifier[group_input_identifier(modifier.node_group, "Radius Scale")] = float(
            look.get("sizeMultiplier", 1.0))
        obj.data.materials.append(material)
        if "view3d" in keyswarm_camera(manifest):
            camera_object = make_view3d_camera(title + " camera", manifest)
        else:
            camera_object = make_camera(title + " camera", keyswarm_camera(manifest))
        created += [(bpy.data.cameras, camera_object.data), (bpy.data.objects, camera_object)]
    except Exception:
        remove_blocks(created)
        raise
    context.collection.objects.link(obj)
    context.collection.objects.link(camera_object)
    set_up_scene(scene, manifest, camera_object)
    ensure_handlers()
    scene.frame_set(first)
    for other in context.view_layer.objects:
        other.select_set(False)
    obj.select_set(True)
    context.view_layer.objects.active = obj
    return obj


class ImportKeyswarmCache(bpy.types.Operator, ImportHelper):
    """Import a Keyswarm particle cache folder (manifest.json and one PLY per frame)"""

    bl_idname = "import_scene.keyswarm_cache"
    bl_label = "Import Keyswarm cache"
    bl_options = {"REGISTER", "UNDO"}

    filename_ext = ".json"
    filter_glob: StringProperty(default="manifest.json", options={"HIDDEN"})
    directory: StringProperty(name="Cache folder", subtype="DIR_PATH",
                              description="The folder `keyswarm render --ply` wrote")

    def execute(self, context):
        path = self.filepath if self.filepath and not os.path.isdir(self.filepath) else self.directory
        if not path:
            self.report({"ERROR"}, "Keyswarm cache: give the cache folder or its manifest.json")
            return {"CANCELLED"}
        try:
            obj = import_cache(context, path)
        except CacheError as e:
            self.report({"ERROR"}, "Keyswarm cache: %s" % e)
            return {"CANCELLED"}
        self.report({"INFO"}, "Keyswarm cache: %s follows %s" % (obj.name, obj[PROP_MANIFEST]))
        return {"FINISHED"}


def menu_import(self, _context):
    self.layout.operator(ImportKeyswarmCache.bl_idname, text="Keyswarm cache (manifest.json)")


def register():
    bpy.utils.register_class(ImportKeyswarmCache)
    bpy.types.TOPBAR_MT_file_import.append(menu_import)
    ensure_handlers()


def unregister():
    bpy.types.TOPBAR_MT_file_import.remove(menu_import)
    bpy.utils.unregister_class(ImportKeyswarmCache)
    if on_frame_change in bpy.app.handlers.frame_change_post:
        bpy.app.handlers.frame_change_post.remove(on_frame_change)
    if on_load in bpy.app.handlers.load_post:
        bpy.app.handlers.load_post.remove(on_load)


if __name__ == "__main__":
    register()
