# Writes the test drawings of tests/reports/drawings/ and the bundled drawing
# cases/cad/fixture_parts.dxf the way CAD programs lay DXF out: group codes on their own
# lines (right-aligned to three columns, CR LF), a HEADER, TABLES with layers, BLOCKS,
# ENTITIES with handles and, for R2000+, AcDbEntity subclass markers.
#   python3 tests/reports/drawings/make_drawings.py tests/reports/drawings cases/cad
import sys

class Dxf:
    def __init__(self, version="AC1015", insunits=4, layers=("0",)):
        self.version = version
        self.r12 = version == "AC1009"
        self.insunits = insunits
        self.layers = list(layers)
        self.blocks = []
        self.entities = []
        self.handle = 0x100

    def next_handle(self):
        self.handle += 1
        return "%X" % self.handle

    def ent(self, kind, layer, subclass, groups, target=None):
        out = [(0, kind), (5, self.next_handle())]
        if not self.r12:
            out.append((100, "AcDbEntity"))
        out.append((8, layer))
        if not self.r12 and subclass:
            for s in subclass if isinstance(subclass, (list, tuple)) else [subclass]:
                out.append((100, s))
        out += groups
        (self.entities if target is None else target).extend(out)
        return out

    def line(self, a, b, layer="PART", target=None):
        self.ent("LINE", layer, "AcDbLine", [(10, a[0]), (20, a[1]), (30, "0.0"), (11, b[0]), (21, b[1]), (31, "0.0")], target)

    def arc(self, c, r, a0, a1, layer="PART", target=None):
        self.ent("ARC", layer, ["AcDbCircle"], [(10, c[0]), (20, c[1]), (30, "0.0"), (40, r)] +
                 ([] if self.r12 else [(100, "AcDbArc")]) + [(50, a0), (51, a1)], target)

    def circle(self, c, r, layer="PART", target=None):
        self.ent("CIRCLE", layer, "AcDbCircle", [(10, c[0]), (20, c[1]), (30, "0.0"), (40, r)], target)

    def lwpolyline(self, pts, closed, layer="PART", target=None):
        g = [(90, len(pts)), (70, 1 if closed else 0), (43, "0.0")]
        for p in pts:
            g += [(10, p[0]), (20, p[1])]
            if len(p) > 2:
                g.append((42, p[2]))
        self.ent("LWPOLYLINE", layer, "AcDbPolyline", g, target)

    def polyline(self, pts, closed, layer="PART", target=None):
        t = self.entities if target is None else target
        self.ent("POLYLINE", layer, "AcDb2dPolyline", [(66, 1), (10, "0.0"), (20, "0.0"), (30, "0.0"), (70, 1 if closed else 0)], t)
        for p in pts:
            g = [(10, p[0]), (20, p[1]), (30, "0.0")]
            if len(p) > 2:
                g.append((42, p[2]))
            self.ent("VERTEX", layer, ["AcDbVertex", "AcDb2dVertex"], g, t)
        self.ent("SEQEND", layer, None, [], t)

    def ellipse(self, c, major, ratio, s0, s1, layer="PART", target=None):
        self.ent("ELLIPSE", layer, "AcDbEllipse", [(10, c[0]), (20, c[1]), (30, "0.0"), (11, major[0]), (21, major[1]),
                 (31, "0.0"), (210, "0.0"), (220, "0.0"), (230, "1.0"), (40, ratio), (41, s0), (42, s1)], target)

    def spline(self, degree, knots, ctrl, layer="PART", target=None):
        g = [(210, "0.0"), (220, "0.0"), (230, "1.0"), (70, 8), (71, degree), (72, len(knots)), (73, len(ctrl)), (74, 0)]
        g += [(40, k) for k in knots]
        for p in ctrl:
            g += [(10, p[0]), (20, p[1]), (30, "0.0")]
        self.ent("SPLINE", layer, "AcDbSpline", g, target)

    def point(self, p, layer="COF", target=None):
        self.ent("POINT", layer, "AcDbPoint", [(10, p[0]), (20, p[1]), (30, "0.0")], target)

    def text(self, p, s, layer="LABELS", target=None):
        self.ent("TEXT", layer, "AcDbText", [(10, p[0]), (20, p[1]), (30, "0.0"), (40, "2.5"), (1, s)] +
                 ([] if self.r12 else [(100, "AcDbText")]), target)

    def insert(self, name, at, scale=(1, 1), rot="0.0", layer="PART", target=None):
        self.ent("INSERT", layer, "AcDbBlockReference", [(2, name), (10, at[0]), (20, at[1]), (30, "0.0"),
                 (41, scale[0]), (42, scale[1]), (43, "1.0"), (50, rot)], target)

    def block(self, name, base=("0.0", "0.0")):
        body = []
        self.blocks.append((name, base, body))
        return body

    def text_out(self):
        g = [(0, "SECTION"), (2, "HEADER"), (9, "$ACADVER"), (1, self.version)]
        if self.insunits is not None:
            g += [(9, "$INSUNITS"), (70, self.insunits)]
        g += [(9, "$EXTMIN"), (10, "0.0"), (20, "0.0"), (30, "0.0"), (0, "ENDSEC")]
        g += [(0, "SECTION"), (2, "TABLES"), (0, "TABLE"), (2, "LAYER"), (5, "2")]
        if not self.r12:
            g += [(100, "AcDbSymbolTable")]
        g += [(70, len(self.layers))]
        for i, l in enumerate(self.layers):
            g += [(0, "LAYER"), (5, "%X" % (0x10 + i))]
            if not self.r12:
                g += [(100, "AcDbSymbolTableRecord"), (100, "AcDbLayerTableRecord")]
            g += [(2, l), (70, 0), (62, 7), (6, "CONTINUOUS")]
        g += [(0, "ENDTAB"), (0, "ENDSEC")]
        g += [(0, "SECTION"), (2, "BLOCKS")]
        for name, base, body in self.blocks:
            g += [(0, "BLOCK"), (5, self.next_handle())]
            if not self.r12:
                g += [(100, "AcDbEntity"), (8, "0"), (100, "AcDbBlockBegin")]
            else:
                g += [(8, "0")]
            g += [(2, name), (70, 0), (10, base[0]), (20, base[1]), (30, "0.0"), (3, name), (1, "")]
            g += body
            g += [(0, "ENDBLK"), (5, self.next_handle())]
            if not self.r12:
                g += [(100, "AcDbEntity"), (8, "0"), (100, "AcDbBlockEnd")]
            else:
                g += [(8, "0")]
        g += [(0, "ENDSEC"), (0, "SECTION"), (2, "ENTITIES")] + self.entities + [(0, "ENDSEC")]
        if not self.r12:
            g += [(0, "SECTION"), (2, "OBJECTS"), (0, "DICTIONARY"), (5, "C"), (100, "AcDbDictionary"), (0, "ENDSEC")]
        g += [(0, "EOF")]
        return "".join("%3d\r\n%s\r\n" % (c, v) for c, v in g)

    def save(self, path):
        with open(path, "w", newline="") as f:
            f.write(self.text_out())

D = sys.argv[1]
CAD = sys.argv[2]

# 1. A 40 x 20 rectangle as four LINEs, shuffled in order and direction.
d = Dxf(layers=["0", "PART"])
d.line(("40.0", "20.0"), ("40.0", "0.0"))
d.line(("0.0", "0.0"), ("0.0", "20.0"))
d.line(("40.0", "0.0"), ("0.0", "0.0"))
d.line(("40.0", "20.0"), ("0.0", "20.0"))
d.save(D + "/rectangle_lines.dxf")

# 2. The same rectangle with its top right corner rounded by an arc of radius 5.
d = Dxf(layers=["0", "PART"])
d.line(("0.0", "0.0"), ("40.0", "0.0"))
d.line(("40.0", "0.0"), ("40.0", "15.0"))
d.arc(("35.0", "15.0"), "5.0", "0.0", "90.0")
d.line(("35.0", "20.0"), ("0.0", "20.0"))
d.line(("0.0", "20.0"), ("0.0", "0.0"))
d.save(D + "/rounded_corner.dxf")

# 3. An LWPOLYLINE with bulges: a 30 x 10 slot whose short sides are half circles
#    (bulge 1 = a half circle), and a straight notch-free bottom.
d = Dxf(layers=["0", "PART"])
d.lwpolyline([("0.0", "0.0"), ("30.0", "0.0", "1.0"), ("30.0", "10.0"), ("0.0", "10.0", "1.0")], True)
d.save(D + "/slot_bulges.dxf")

# 4. Nested blocks, R12: block TRIANGLE (a right triangle 0,0 4,0 0,3 as a POLYLINE),
#    block PAIR inserts TRIANGLE twice (at 0,0 and, rotated 180 degrees, at 20,10), the
#    drawing inserts PAIR at 100,50 scaled by 2.
d = Dxf(version="AC1009", insunits=4, layers=["0", "PART"])
tri = d.block("TRIANGLE")
d.polyline([("0", "0"), ("4", "0"), ("0", "3")], True, layer="0", target=tri)
pair = d.block("PAIR")
d.insert("TRIANGLE", ("0", "0"), layer="0", target=pair)
d.insert("TRIANGLE", ("20", "10"), rot="180", layer="0", target=pair)
d.insert("PAIR", ("100", "50"), scale=("2", "2"), layer="PART")
d.save(D + "/nested_blocks_r12.dxf")

# 5. Several parts with holes and a contact layer, R2000, inches:
#    part A: square 0..10 with a round hole (circle r 2 at 5,5) and a square hole; its
#            contacts drawn on CONTACTS: two segments on the bottom and left sides, one
#            labelled "fence" by a TEXT on it; COF point at 4,6.
#    part B: a disk of radius 3 at 30,5.
#    part C: an L-shape (20,20)..(32,20)..(32,24)..(24,24)..(24,32)..(20,32) as an
#            LWPOLYLINE, with a TEXT "bracket" inside naming it.
d = Dxf(insunits=1, layers=["0", "PART", "CONTACTS", "COF", "LABELS"])
d.lwpolyline([("0", "0"), ("10", "0"), ("10", "10"), ("0", "10")], True)
d.circle(("5", "5"), "2")
d.lwpolyline([("7", "1"), ("9", "1"), ("9", "2.5"), ("7", "2.5")], True)
d.line(("2", "0"), ("8", "0"), layer="CONTACTS")
d.line(("0", "1"), ("0", "9"), layer="CONTACTS")
d.text(("5", "0"), "fence")
d.point(("4", "8"))
d.circle(("30", "5"), "3")
d.lwpolyline([("20", "20"), ("32", "20"), ("32", "24"), ("24", "24"), ("24", "32"), ("20", "32")], True)
d.text(("21", "21"), "bracket")
d.save(D + "/parts_with_holes.dxf")

# 6. Curves: an ellipse part (contacts drawn), a spline-bounded part.
d = Dxf(layers=["0", "PART", "CONTACTS"])
# A "D": a straight side from (0,-5) to (0,5) and a clamped quadratic B-spline back.
d.line(("0", "5"), ("0", "-5"))
d.spline(2, ["0", "0", "0", "1", "2", "2", "2"], [("0", "-5"), ("8", "-5"), ("8", "5"), ("0", "5")])
d.save(D + "/spline_d.dxf")

# The bundled drawing (cases/cad/fixture_parts.dxf, millimetres), five parts a fixture
# designer might draw:
#   PLATE: 60 x 30 with its two right corners rounded (radius 6), a round hole (radius 5
#          at 15, 15); its contacts drawn on CONTACTS: the left side ("fence") and the
#          bottom's left half ("pusher"); its COF marked on COF at (24, 15);
#   BRACKET (a block inserted twice, the second rotated by 90 degrees): an L with a
#          notch bridged by a hull edge;
#   SLOT: a 40 x 12 slot of two half circles (bulges) with a rectangular hole;
#   DISK: a disk of radius 10;
#   CAM: a straight side closed by a clamped cubic spline.
d = Dxf(layers=["0", "PART", "CONTACTS", "COF", "LABELS"])
d.line(("0", "0"), ("54", "0"))
d.arc(("54", "6"), "6", "270", "0")
d.line(("60", "6"), ("60", "24"))
d.arc(("54", "24"), "6", "0", "90")
d.line(("54", "30"), ("0", "30"))
d.line(("0", "30"), ("0", "0"))
d.circle(("15", "15"), "5")
d.line(("0", "2"), ("0", "28"), layer="CONTACTS")
d.text(("0", "15"), "fence")
d.line(("2", "0"), ("27", "0"), layer="CONTACTS")
d.text(("14.5", "0"), "pusher")
d.point(("24", "15"))
d.text(("40", "15"), "plate")
b = d.block("BRACKET")
d.lwpolyline([("0", "0"), ("30", "0"), ("30", "8"), ("8", "8"), ("8", "30"), ("0", "30")], True, layer="0", target=b)
d.insert("BRACKET", ("80", "0"))
d.insert("BRACKET", ("160", "0"), rot="90.0")
d.lwpolyline([("0", "50"), ("40", "50", "1.0"), ("40", "62"), ("0", "62", "1.0")], True)
d.lwpolyline([("10", "54"), ("30", "54"), ("30", "58"), ("10", "58")], True)
d.text(("5", "56"), "slot")
d.circle(("80", "60"), "10")
d.text(("80", "60"), "disk")
d.line(("120", "70"), ("120", "50"))
d.spline(3, ["0", "0", "0", "0", "1", "1", "1", "1"], [("120", "50"), ("140", "45"), ("140", "75"), ("120", "70")])
d.text(("125", "60"), "cam")
d.save(CAD + "/fixture_parts.dxf")
