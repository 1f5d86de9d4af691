"""Writes the homework's mesh: UV spheres of 24 x 13 vertices (576 faces each) as OBJ.

usage: python3 uv_spheres.py OUT.obj NAME:CX [NAME:CX ...]
Each sphere has radius 1 and centre (CX, 0, 0); its vertices carry their exact normals
(vn), and its faces follow `usemtl NAME`, so spectrad shade gives them the material NAME.
"""
import math
import sys

NU, NV = 24, 13  # around, and pole to pole


def main():
    out, base = ["# spectrad homework: UV spheres, %d x %d vertices each" % (NU, NV)], 0
    for spec in sys.argv[2:]:
        name, cx = spec.split(":")
        for j in range(NV):
            th = math.pi * j / (NV - 1)
            for i in range(NU):
                ph = 2 * math.pi * i / NU
                n = (math.sin(th) * math.cos(ph), math.cos(th), math.sin(th) * math.sin(ph))
                out.append("v %.12f %.12f %.12f" % (float(cx) + n[0], n[1], n[2]))
                out.append("vn %.12f %.12f %.12f" % n)
        out.append("usemtl " + name)
        for j in range(NV - 1):
            for i in range(NU):
                a = base + j * NU + i + 1
                b = base + j * NU + (i + 1) % NU + 1
                out.append("f %d//%d %d//%d %d//%d" % (a, a, a + NU, a + NU, b, b))
                out.append("f %d//%d %d//%d %d//%d" % (b, b, a + NU, a + NU, b + NU, b + NU))
        base += NU * NV
    with open(sys.argv[1], "w") as f:
        f.write("\n".join(out) + "\n")


if __name__ == "__main__":
    main()
