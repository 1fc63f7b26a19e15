"""Builds the randomised Blender scene of one photoreal test scene (runs inside Blender 3.4).

Every random choice comes from the numpy Generator passed in; units are metres in Blender
(model PLYs are in mm and scaled by 1e-3 on import). See docs/photoreal.md for the ranges.
"""
import bpy
import numpy as np
from mathutils import Matrix, Vector

TEXTURES = ("noise", "wave", "voronoi", "brick", "checker", "musgrave")


def kelvin_to_rgb(kelvin):
    """Linear RGB (max 1) of a black body at `kelvin` (Tanner Helland's fit, 1000-40000 K)."""
    t = kelvin / 100.0
    r = 255.0 if t <= 66 else 329.698727446 * (t - 60) ** -0.1332047592
    g = 99.4708025861 * np.log(t) - 161.1195681661 if t <= 66 else \
        288.1221695283 * (t - 60) ** -0.0755148492
    b = 255.0 if t >= 66 else (0.0 if t <= 19 else 138.5177312231 * np.log(t - 10) - 305.0447927307)
    srgb = np.clip(np.array([r, g, b]) / 255.0, 0.0, 1.0)
    lin = np.where(srgb <= 0.04045, srgb / 12.92, ((srgb + 0.055) / 1.055) ** 2.4)
    return lin / lin.max()


def srgb_to_linear(c):
    c = np.asarray(c, dtype=np.float64)
    return np.where(c <= 0.04045, c / 12.92, ((c + 0.055) / 1.055) ** 2.4)


def mesh_object(name, verts_m, faces, colors=None):
    """A smooth-shaded mesh object (vertices in metres) with an optional 'Col' colour attribute
    (colours are sRGB in [0, 1], stored linear)."""
    mesh = bpy.data.meshes.new(name)
    mesh.vertices.add(len(verts_m))
    mesh.vertices.foreach_set("co", np.asarray(verts_m, np.float32).ravel())
    mesh.loops.add(3 * len(faces))
    mesh.loops.foreach_set("vertex_index", np.asarray(faces, np.int32).ravel())
    mesh.polygons.add(len(faces))
    mesh.polygons.foreach_set("loop_start", np.arange(0, 3 * len(faces), 3, dtype=np.int32))
    mesh.polygons.foreach_set("loop_total", np.full(len(faces), 3, np.int32))
    mesh.polygons.foreach_set("use_smooth", np.ones(len(faces), bool))
    if colors is not None:
        attr = mesh.color_attributes.new("Col", "FLOAT_COLOR", "POINT")
        rgba = np.ones((len(verts_m), 4), np.float32)
        rgba[:, :3] = srgb_to_linear(colors)
        attr.data.foreach_set("color", rgba.ravel())
    mesh.update()
    mesh.validate()
    obj = bpy.data.objects.new(name, mesh)
    bpy.context.scene.collection.objects.link(obj)
    return obj


def _principled(mat):
    mat.use_nodes = True
    nt = mat.node_tree
    return nt, nt.nodes["Principled BSDF"]


def object_material(name, rng, base_rgb=None):
    """Principled BSDF from the vertex colours (or `base_rgb`), roughness, metallic, specular,
    clearcoat randomised; roughness varies over the surface with a noise texture."""
    mat = bpy.data.materials.new(name)
    nt, bsdf = _principled(mat)
    if base_rgb is None:
        col = nt.nodes.new("ShaderNodeAttribute")
        col.attribute_name = "Col"
        nt.links.new(col.outputs["Color"], bsdf.inputs["Base Color"])
    else:
        bsdf.inputs["Base Color"].default_value = (*srgb_to_linear(base_rgb), 1.0)
    rough = rng.uniform(0.15, 0.8)
    noise = nt.nodes.new("ShaderNodeTexNoise")
    noise.inputs["Scale"].default_value = rng.uniform(20.0, 200.0)
    ramp = nt.nodes.new("ShaderNodeMapRange")
    ramp.inputs["To Min"].default_value = max(0.05, rough - 0.1)
    ramp.inputs["To Max"].default_value = min(1.0, rough + 0.1)
    nt.links.new(noise.outputs["Fac"], ramp.inputs["Value"])
    nt.links.new(ramp.outputs["Result"], bsdf.inputs["Roughness"])
    bsdf.inputs["Metallic"].default_value = rng.uniform(0.0, 0.6) if rng.random() < 0.25 else 0.0
    bsdf.inputs["Specular"].default_value = rng.uniform(0.3, 0.7)
    bsdf.inputs["Clearcoat"].default_value = rng.uniform(0.0, 0.5) if rng.random() < 0.3 else 0.0
    return mat


def texture_material(name, rng):
    """A backdrop/ground material: one of TEXTURES with two random colours, bump from the same
    texture, random scale and roughness."""
    mat = bpy.data.materials.new(name)
    nt, bsdf = _principled(mat)
    kind = TEXTURES[rng.integers(len(TEXTURES))]
    tex = nt.nodes.new({"noise": "ShaderNodeTexNoise", "wave": "ShaderNodeTexWave",
                        "voronoi": "ShaderNodeTexVoronoi", "brick": "ShaderNodeTexBrick",
                        "checker": "ShaderNodeTexChecker",
                        "musgrave": "ShaderNodeTexMusgrave"}[kind])
    coord = nt.nodes.new("ShaderNodeTexCoord")
    nt.links.new(coord.outputs["Object"], tex.inputs["Vector"])
    tex.inputs["Scale"].default_value = rng.uniform(4.0, 30.0) if kind != "noise" else \
        rng.uniform(5.0, 60.0)
    if kind == "wave":
        tex.inputs["Distortion"].default_value = rng.uniform(0.0, 8.0)
    fac = tex.outputs["Fac"] if "Fac" in tex.outputs else tex.outputs["Distance"]
    c0 = rng.uniform(0.05, 0.9, 3)
    c1 = np.clip(0.5 * c0 + 0.5 * rng.uniform(0.05, 0.95, 3), 0, 1) * rng.uniform(0.4, 1.2)
    ramp = nt.nodes.new("ShaderNodeValToRGB")
    lo = rng.uniform(0.2, 0.45)  # a steeper ramp: visible texture contrast
    ramp.color_ramp.elements[0].position, ramp.color_ramp.elements[1].position = lo, 1.0 - lo
    ramp.color_ramp.elements[0].color = (*srgb_to_linear(c0), 1.0)
    ramp.color_ramp.elements[1].color = (*srgb_to_linear(np.clip(c1, 0, 1)), 1.0)
    nt.links.new(fac, ramp.inputs["Fac"])
    nt.links.new(ramp.outputs["Color"], bsdf.inputs["Base Color"])
    bump = nt.nodes.new("ShaderNodeBump")
    bump.inputs["Strength"].default_value = rng.uniform(0.05, 0.5)
    bump.inputs["Distance"].default_value = 0.01
    nt.links.new(fac, bump.inputs["Height"])
    nt.links.new(bump.outputs["Normal"], bsdf.inputs["Normal"])
    bsdf.inputs["Roughness"].default_value = rng.uniform(0.3, 0.95)
    bsdf.inputs["Specular"].default_value = rng.uniform(0.2, 0.6)
    return mat, kind


def plane(name, size_x, size_y, matrix):
    h = np.array([size_x, size_y]) / 2.0
    verts = np.array([[-h[0], -h[1], 0], [h[0], -h[1], 0], [h[0], h[1], 0], [-h[0], h[1], 0]])
    obj = mesh_object(name, verts, np.array([[0, 1, 2], [0, 2, 3]]))
    obj.matrix_world = Matrix(matrix.tolist())
    return obj


def build_room(rng):
    """Ground plane z = 0 and four walls at a random distance; returns (objects, half-size m,
    texture kinds)."""
    half = rng.uniform(1.2, 2.5)
    objs, kinds = [plane("ground", 2 * half, 2 * half, np.eye(4))], []
    for k in range(4):
        a = k * np.pi / 2.0
        m = np.eye(4)
        c, s = np.cos(a), np.sin(a)
        # wall normal points to the centre: rotate a plane (normal +z) to face -(c, s, 0)
        m[:3, :3] = np.array([[s, 0, -c], [-c, 0, -s], [0, 1, 0]])
        m[:3, 3] = [half * c, half * s, 1.0]
        objs.append(plane(f"wall{k}", 2 * half, 2.0, m))
    for o in objs:
        mat, kind = texture_material(o.name + "_mat", rng)
        o.data.materials.append(mat)
        kinds.append(kind)
    return objs, half, kinds


def add_area_lights(rng, target):
    """2-4 area lights on the upper hemisphere around `target`, aimed at it; returns their
    descriptions."""
    out = []
    for k in range(int(rng.integers(2, 5))):
        radius, elev, azim = rng.uniform(0.8, 2.0), np.radians(rng.uniform(25, 80)), \
            rng.uniform(0, 2 * np.pi)
        kelvin = rng.uniform(2700.0, 7000.0)
        light = bpy.data.lights.new(f"area{k}", "AREA")
        light.shape = "RECTANGLE"
        light.size, light.size_y = rng.uniform(0.1, 1.0), rng.uniform(0.1, 1.0)
        light.energy = rng.uniform(20.0, 120.0) * radius ** 2
        light.color = tuple(kelvin_to_rgb(kelvin))
        obj = bpy.data.objects.new(f"area{k}", light)
        bpy.context.scene.collection.objects.link(obj)
        pos = Vector(target) + radius * Vector((np.cos(elev) * np.cos(azim),
                                                np.cos(elev) * np.sin(azim), np.sin(elev)))
        obj.location = pos
        obj.rotation_mode = "QUATERNION"
        obj.rotation_quaternion = (Vector(target) - pos).to_track_quat("-Z", "Y")
        out.append({"kelvin": round(kelvin), "size": [light.size, light.size_y],
                    "energy_w": light.energy})
    return out


def set_world(rng):
    """A procedural sky (Hosek-Wilkie) or a horizon-to-zenith gradient world, random strength."""
    world = bpy.data.worlds.new("world")
    bpy.context.scene.world = world
    world.use_nodes = True
    nt = world.node_tree
    bg = nt.nodes["Background"]
    if rng.random() < 0.5:
        sky = nt.nodes.new("ShaderNodeTexSky")
        sky.sky_type = "HOSEK_WILKIE"
        elev, azim = np.radians(rng.uniform(10, 70)), rng.uniform(0, 2 * np.pi)
        sky.sun_direction = (np.cos(elev) * np.cos(azim), np.cos(elev) * np.sin(azim),
                             np.sin(elev))
        sky.turbidity = rng.uniform(2.0, 6.0)
        nt.links.new(sky.outputs["Color"], bg.inputs["Color"])
        strength, kind = rng.uniform(0.1, 0.5), "sky"
    else:
        coord = nt.nodes.new("ShaderNodeTexCoord")
        sep = nt.nodes.new("ShaderNodeSeparateXYZ")
        ramp = nt.nodes.new("ShaderNodeValToRGB")
        nt.links.new(coord.outputs["Generated"], sep.inputs["Vector"])
        nt.links.new(sep.outputs["Z"], ramp.inputs["Fac"])
        horizon = rng.uniform(0.5, 1.0, 3)
        zenith = np.array([0.3, 0.45, 0.8]) * rng.uniform(0.5, 1.2) if rng.random() < 0.6 \
            else rng.uniform(0.2, 1.0, 3)
        ramp.color_ramp.elements[0].color = (*srgb_to_linear(horizon), 1.0)
        ramp.color_ramp.elements[1].color = (*srgb_to_linear(np.clip(zenith, 0, 1)), 1.0)
        nt.links.new(ramp.outputs["Color"], bg.inputs["Color"])
        strength, kind = rng.uniform(0.2, 1.0), "gradient"
    bg.inputs["Strength"].default_value = strength
    return {"kind": kind, "strength": strength}


def distractor(name, rng):
    """An unannotated occluder: a cube, cylinder, sphere or cone of 40-120 mm, random material;
    returns (object, vertices in its frame (m))."""
    kind = ("cube", "cylinder", "sphere", "cone")[rng.integers(4)]
    size = rng.uniform(0.04, 0.12)
    n = 32
    u = np.arange(n) * 2 * np.pi / n
    if kind == "cube":
        v = np.array([[x, y, z] for z in (-1, 1) for y in (-1, 1) for x in (-1, 1)], float) / 2
        f = [[0, 2, 3], [0, 3, 1], [4, 5, 7], [4, 7, 6], [0, 1, 5], [0, 5, 4], [2, 6, 7],
             [2, 7, 3], [0, 4, 6], [0, 6, 2], [1, 3, 7], [1, 7, 5]]
    elif kind == "sphere":
        th = (np.arange(15) + 1) * np.pi / 16
        v = [[0, 0, 0.5]] + [[0.5 * np.sin(t) * np.cos(a), 0.5 * np.sin(t) * np.sin(a),
                             0.5 * np.cos(t)] for t in th for a in u] + [[0, 0, -0.5]]
        v = np.array(v)
        f = [[0, 1 + i, 1 + (i + 1) % n] for i in range(n)]
        for j in range(14):
            for i in range(n):
                a, b = 1 + j * n + i, 1 + j * n + (i + 1) % n
                f += [[a, a + n, b + n], [a, b + n, b]]
        last = len(v) - 1
        f += [[last, 1 + 14 * n + (i + 1) % n, 1 + 14 * n + i] for i in range(n)]
    else:
        top = 0.5 if kind == "cylinder" else 0.02
        v = np.array([[0, 0, -0.5], [0, 0, 0.5]] + [[0.5 * np.cos(a), 0.5 * np.sin(a), -0.5]
                                                    for a in u] +
                     [[top * np.cos(a), top * np.sin(a), 0.5] for a in u])
        f = []
        for i in range(n):
            i1 = (i + 1) % n
            f += [[0, 2 + i1, 2 + i], [1, 2 + n + i, 2 + n + i1],
                  [2 + i, 2 + i1, 2 + n + i1], [2 + i, 2 + n + i1, 2 + n + i]]
    v = np.asarray(v) * size * np.array([1.0, 1.0, rng.uniform(0.7, 2.0)])
    obj = mesh_object(name, v, np.array(f))
    obj.data.materials.append(object_material(name + "_mat", rng, rng.uniform(0.05, 0.95, 3)))
    return obj, v
