#!/usr/bin/env python3
"""Writes the seed corpora of the fuzz harnesses into corpus/<harness>/ and
their dictionaries into dict/<harness>.dict.

Every seed is a small valid input (or one a reader should refuse in a
particular way), so the fuzzer starts from the formats' interesting paths.
Run it again after changing it; the files are committed.
BM_DEFAULT_PARAMS names the full default parameter set (bumpsim params --out).
"""
import base64
import json
import os
import shutil
import struct
import zlib

HERE = os.path.dirname(os.path.abspath(__file__))
CORPUS = os.path.join(HERE, "corpus")


def png(width, height, bit_depth, color_type, rows, interlace=0, extra_chunks=()):
    def chunk(kind, body):
        data = kind + body
        return struct.pack(">I", len(body)) + data + struct.pack(">I", zlib.crc32(data))

    ihdr = struct.pack(">IIBBBBB", width, height, bit_depth, color_type, 0, 0, interlace)
    raw = b"".join(b"\0" + row for row in rows)
    out = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", ihdr)
    for kind, body in extra_chunks:
        out += chunk(kind, body)
    return out + chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b"")


def gray8(w, h):
    return [bytes((x * 60 + y * 20) & 0xFF for x in range(w)) for y in range(h)]


def gray16(w, h):
    return [b"".join(struct.pack(">H", x * 9000 + y * 300) for x in range(w)) for y in range(h)]


def rgb8(w, h):
    return [bytes(v for x in range(w) for v in (40 * x + 10, 40 * y + 20, 255)) for y in range(h)]


def pngs():
    return {
        "gray8.png": png(4, 4, 8, 0, gray8(4, 4)),
        "gray16.png": png(3, 2, 16, 0, gray16(3, 2)),
        "gray1.png": png(8, 2, 1, 0, [b"\xa5", b"\x5a"]),
        "gray4_trns.png": png(2, 2, 4, 0, [b"\x1f", b"\xf1"], extra_chunks=[(b"tRNS", b"\0\1")]),
        "gray8_short.png": png(4, 4, 8, 0, gray8(4, 1)),
        "gray8_adam7.png": png(1, 1, 8, 0, [b"\x80"], interlace=1),
        "rgb8.png": png(4, 4, 8, 2, rgb8(4, 4)),
        "rgba8.png": png(2, 1, 8, 6, [b"\x80\x80\xff\xff\x80\x80\xff\x00"]),
        "palette.png": png(2, 1, 8, 3, [b"\x00\x01"], extra_chunks=[(b"PLTE", b"\x80\x80\xff\x00\x00\x00")]),
        "gray_alpha.png": png(1, 1, 8, 4, [b"\x80\xff"]),
        "text_chunk.png": png(1, 1, 8, 0, [b"\x80"], extra_chunks=[(b"tEXt", b"Comment\0bumpsim")]),
    }


def pgms():
    return {
        "p2.pgm": b"P2\n# plain\n3 2\n255\n0 128 255\n64 32 16\n",
        "p2_wide.pgm": b"P2 2 2 65535 0 65535 1000 30000\n",
        "p5_8.pgm": b"P5\n4 2\n255\n" + bytes(range(0, 256, 32)),
        "p5_16.pgm": b"P5\n2 2\n1023\n" + struct.pack(">4H", 0, 1023, 512, 7),
        "p5_maxval1.pgm": b"P5 3 1 1\n\x00\x01\x00",
    }


def pfms():
    samples = [0.0, 0.25, 0.5, 1.0, -2.0, 3.5]
    return {
        "little.pfm": b"Pf\n3 2\n-1.0\n" + struct.pack("<6f", *samples),
        "big.pfm": b"Pf\n2 3\n1.0\n" + struct.pack(">6f", *samples),
        "one.pfm": b"Pf 1 1 -0.5\n" + struct.pack("<f", 0.75),
    }


def default_params():
    defaults = os.path.join(HERE, "..", "..", "build", "fuzz", "defaults.json")
    with open(os.environ.get("BM_DEFAULT_PARAMS", defaults), "rb") as f:
        return f.read()


def params():
    full = default_params()
    return {
        "defaults.json": full,
        "empty.json": b"{}\n",
        "host.json": json.dumps({"host": {}}).encode(),
        "angular.json": b'{"angular_unit": {"angle_bits": 10, "sampler": "bilinear"}}\n',
        "light.json": b'{"light_unit": {"renormalize": "table", "interp_bits": 20}}\n',
        "memory.json": b'{"memory_system": {"kind": "shared", "l2_bytes": 65536}}\n',
        "unknown.json": b'{"angular_unit": {"nope": 1}}\n',
        "duplicate.json": b'{"host": {}, "host": {}}\n',
    }


def quad_buffer():
    positions = [(-1, -1, 0), (1, -1, 0), (1, 1, 0), (-1, 1, 0)]
    normals = [(0, 0, 1)] * 4
    uvs = [(0, 1), (1, 1), (1, 0), (0, 0)]
    tangents = [(1, 0, 0, 1)] * 4
    out = b"".join(struct.pack("<3f", *p) for p in positions)
    out += b"".join(struct.pack("<3f", *n) for n in normals)
    out += b"".join(struct.pack("<2f", *t) for t in uvs)
    out += b"".join(struct.pack("<4f", *t) for t in tangents)
    out += struct.pack("<6H", 0, 1, 2, 0, 2, 3)
    return out


def quad_gltf(buffer_uri, buffer_length, texture=True):
    views = [(0, 48, 34962), (48, 48, 34962), (96, 32, 34962), (128, 64, 34962), (192, 12, 34963)]
    accessors = [
        {"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3",
         "min": [-1, -1, 0], "max": [1, 1, 0]},
        {"bufferView": 1, "componentType": 5126, "count": 4, "type": "VEC3"},
        {"bufferView": 2, "componentType": 5126, "count": 4, "type": "VEC2"},
        {"bufferView": 3, "componentType": 5126, "count": 4, "type": "VEC4"},
        {"bufferView": 4, "componentType": 5123, "count": 6, "type": "SCALAR"},
    ]
    buffer = {"byteLength": buffer_length}
    if buffer_uri is not None:
        buffer["uri"] = buffer_uri
    material = {"name": "quad"}
    gltf = {
        "asset": {"version": "2.0"},
        "scene": 0,
        "scenes": [{"nodes": [0, 1]}],
        "nodes": [{"mesh": 0}, {"camera": 0, "translation": [0, 0, 5]}],
        "cameras": [{"type": "orthographic",
                     "orthographic": {"xmag": 1, "ymag": 1, "znear": 0.5, "zfar": 10}}],
        "meshes": [{"primitives": [{
            "attributes": {"POSITION": 0, "NORMAL": 1, "TEXCOORD_0": 2, "TANGENT": 3},
            "indices": 4, "material": 0}]}],
        "materials": [material],
        "accessors": accessors,
        "bufferViews": [{"buffer": 0, "byteOffset": o, "byteLength": n, "target": t}
                        for o, n, t in views],
        "buffers": [buffer],
    }
    if texture:
        image = png(4, 4, 8, 2, rgb8(4, 4))
        material["normalTexture"] = {"index": 0, "scale": 1.0}
        gltf["textures"] = [{"source": 0, "sampler": 0}]
        gltf["samplers"] = [{"wrapS": 33071, "wrapT": 10497}]
        gltf["images"] = [{"uri": "data:image/png;base64," + base64.b64encode(image).decode()}]
    return gltf


def data_uri(data):
    return "data:application/octet-stream;base64," + base64.b64encode(data).decode()


def gltfs():
    buf = quad_buffer()
    dumps = lambda j: json.dumps(j, separators=(",", ":")).encode()
    return {
        "embedded.gltf": dumps(quad_gltf(data_uri(buf), len(buf))),
        "embedded_plain.gltf": dumps(quad_gltf(data_uri(buf), len(buf), texture=False)),
        "external.gltf": dumps(quad_gltf("scene.bin", len(buf), texture=False)) + b"\n--bin--\n" + buf,
        "missing_buffer.gltf": dumps(quad_gltf("scene.bin", len(buf), texture=False)),
    }


def glbs():
    buf = quad_buffer()
    gltf = quad_gltf(None, len(buf))
    text = json.dumps(gltf, separators=(",", ":")).encode()
    text += b" " * (-len(text) % 4)
    buf += b"\0" * (-len(buf) % 4)
    body = struct.pack("<I4s", len(text), b"JSON") + text + struct.pack("<I4s", len(buf), b"BIN\0") + buf
    return {"quad.glb": b"glTF" + struct.pack("<II", 2, 12 + len(body)) + body}


def objs():
    quad = (b"mtllib scene.mtl\n"
            b"v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\n"
            b"vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
            b"vn 0 0 1\n"
            b"o quad\ng g0\nusemtl brick\ns 1\nf 1/1/1 2/2/1 3/3/1 4/4/1\n")
    mtl = b"newmtl brick\nKd 0.8 0.8 0.8\nKs 0.5 0.5 0.5\nNs 32\nmap_Bump -bm 0.5 -clamp on t.png\n"
    gray = png(2, 2, 8, 0, gray8(2, 2))
    normal_mtl = b"newmtl brick\nNs 8\nnorm t.png\n"
    return {
        "quad_textured.obj": quad + b"#--mtl--\n" + mtl + b"#--tex--\n" + gray,
        "quad_normal_map.obj": quad + b"#--mtl--\n" + normal_mtl + b"#--tex--\n" + png(2, 2, 8, 2, rgb8(2, 2)),
        "quad_no_texture.obj": quad + b"#--mtl--\n" + mtl,
        "missing_mtl.obj": quad,
        "computed_normals.obj": b"v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3\nf -4 -2 -1\n",
        "polygon.obj": b"v 0 0 0\nv 1 0 0\nv 2 1 0\nv 1 2 0\nv 0 1 0\nf 1 2 3 4 5\nl 1 2\np 3\n",
    }


def options():
    return {
        "size.txt": b"size\n640x480",
        "size_max.txt": b"size\n8192x1",
        "vec3.txt": b"vec3\n1,-2.5,1e3",
        "list.txt": b"list\n0.5,1,2",
        "number.txt": b"number\n-1.25e-3",
        "sweep_range.txt": b"sweep\nangular_unit.angle_bits=8:14:2",
        "sweep_list.txt": b"sweep\n host.renormalize = off,table ",
        "sweep_names.txt": b"sweep\nlight_unit.renormalize=off,table",
        "sweep_number.txt": b"sweep\nmicroarchitecture.clock_mhz=100,400.5,1e3",
        "trace.txt": b"trace\n100:2000",
    }


def dict_entry(token):
    out = ""
    for byte in token.encode("latin-1"):
        c = chr(byte)
        if c in '"\\':
            out += "\\" + c
        elif 0x20 <= byte < 0x7F:
            out += c
        else:
            out += "\\x%02X" % byte
    return '"' + out + '"\n'


def write_dict(harness, tokens):
    with open(os.path.join(HERE, "dict", harness + ".dict"), "w") as f:
        f.write("# Tokens libFuzzer splices into the inputs of %s.\n" % harness)
        for token in dict.fromkeys(tokens):
            f.write(dict_entry(token))


NUMBERS = ["0", "-1", "1e400", "-9e999", "1e-400", "4294967295", "4294967296", "2147483648",
           "9223372036854775807", "9223372036854775808", "18446744073709551616", "0.5", "1.0"]

GLTF_KEYS = [
    "asset", "version", "2.0", "scene", "scenes", "nodes", "children", "mesh", "meshes",
    "primitives", "attributes", "POSITION", "NORMAL", "TEXCOORD_0", "TEXCOORD_1", "TANGENT",
    "indices", "material", "materials", "mode", "normalTexture", "occlusionTexture", "index",
    "texCoord", "scale", "strength", "pbrMetallicRoughness", "textures", "source", "sampler",
    "samplers", "wrapS", "wrapT", "33071", "33648", "10497", "images", "uri", "mimeType",
    "image/png", "image/jpeg", "bufferView", "bufferViews", "buffer", "buffers", "byteOffset",
    "byteLength", "byteStride", "target", "accessors", "componentType", "5120", "5121", "5122",
    "5123", "5125", "5126", "normalized", "count", "type", "SCALAR", "VEC2", "VEC3", "VEC4",
    "MAT4", "min", "max", "sparse", "values", "cameras", "camera", "perspective", "orthographic",
    "yfov", "aspectRatio", "znear", "zfar", "xmag", "ymag", "matrix", "translation", "rotation",
    "extensions", "extensionsUsed", "extensionsRequired", "KHR_texture_transform",
    "KHR_lights_punctual", "lights", "light", "directional", "point", "spot", "intensity",
    "color", "offset", "data:application/octet-stream;base64,", "data:image/png;base64,",
    "scene.bin", "../x", "/etc/passwd", "%2e%2e/", "\n--bin--\n", "null", "true", "false",
]


def dictionaries(defaults):
    param_tokens = []
    for section, body in json.loads(defaults).items():
        param_tokens.append(section)
        for key, value in body.items():
            param_tokens.append(key)
            if isinstance(value, str):
                param_tokens.append(value)
    param_tokens += ["round_half_up", "convergent", "truncate", "nearest", "bilinear", "off",
                     "table", "vector", "angle", "shared", "private", "lru", "linear"]
    return {
        "gltf_fuzz": GLTF_KEYS + NUMBERS,
        "glb_fuzz": GLTF_KEYS + NUMBERS + ["glTF", "JSON", "BIN\0"],
        "params_json_fuzz": param_tokens + NUMBERS,
        "params_file_fuzz": param_tokens + NUMBERS,
        "obj_fuzz": ["v ", "vt ", "vn ", "f ", "l ", "p ", "o ", "g ", "s ", "usemtl ", "mtllib ",
                     "newmtl ", "Ka ", "Kd ", "Ks ", "Ns ", "d ", "illum ", "map_Bump ", "bump ",
                     "norm ", "map_Kd ", "-bm ", "-clamp on ", "-o ", "-s ", "-imfchan ",
                     "scene.mtl", "t.png", "#--mtl--\n", "#--tex--\n", "/", "//", "\\\n",
                     "-2147483648", "nan", "inf"] + NUMBERS,
        "options_fuzz": ["size\n", "vec3\n", "list\n", "number\n", "sweep\n", "trace\n", "x", ",",
                         ":", "=", "e", "E", "+", "-", ".", " ", "\t", "\n", "\v", "0x1p3", "inf",
                         "nan", "angular_unit.angle_bits", "light_unit.renormalize",
                         "microarchitecture.clock_mhz", "host.", "true", "false", "1000000",
                         "999999999999999"] + NUMBERS,
        "png_fuzz": ["\x89PNG\r\n\x1a\n", "IHDR", "IDAT", "IEND", "PLTE", "tRNS", "gAMA", "sRGB",
                     "iCCP", "tEXt", "zTXt", "iTXt", "sBIT", "pHYs", "\0\0\x20\0",
                     "\xff\xff\xff\xff"],
        "pgm_fuzz": ["P2", "P5", "P2\n", "P5\n", "#", "\n", " ", "255", "256", "65535", "65536",
                     "8192", "8193"] + NUMBERS,
        "pfm_fuzz": ["Pf\n", "PF\n", "-1.0", "1.0", "-0", "+1", "8192", "8193", "\0\0\x80\x7f",
                     "\0\0\xc0\x7f"] + NUMBERS,
    }


def main():
    sets = {
        "png_fuzz": pngs(), "pgm_fuzz": pgms(), "pfm_fuzz": pfms(),
        "params_json_fuzz": params(), "params_file_fuzz": params(),
        "gltf_fuzz": gltfs(), "glb_fuzz": glbs(), "obj_fuzz": objs(), "options_fuzz": options(),
    }
    for harness, files in sets.items():
        folder = os.path.join(CORPUS, harness)
        shutil.rmtree(folder, ignore_errors=True)
        os.makedirs(folder)
        for name, data in files.items():
            with open(os.path.join(folder, name), "wb") as f:
                f.write(data)
    os.makedirs(os.path.join(HERE, "dict"), exist_ok=True)
    for harness, tokens in dictionaries(default_params()).items():
        write_dict(harness, tokens)


if __name__ == "__main__":
    main()
