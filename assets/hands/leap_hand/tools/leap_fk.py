#!/usr/bin/env python3
"""Forward kinematics and fingertip-pad check for griplab's LEAP Hand asset (plain Python 3.11).

Reads ../leap_hand.urdf, ../tip.obj, ../thumb_tip.obj and the hand card ../../leap_hand.toml,
and prints, for the card's open and pre-grasp postures:
  - every fingertip pad centre and outward normal in the base link (palm_lower) frame,
  - the thumb-index pad distance, and how it changes along delta_q_grasp,
  - the smallest gap between fingertip meshes, and any collision-geometry overlap between link
    pairs that the card's self_collision_exclude does not list.
It also derives the pad (sensor) frame of each tip mesh, i.e. the numbers that the card's
sensor_xyz_m / sensor_rpy_rad / sensor_radius_m should hold, and checks the card against them.

The pad is the palmar side of the tip mesh: the side the tip moves towards when the finger's
last joint flexes (positive joint angle; the axis is -z of the tip link, so the palmar side is
-x; the report checks this). Pad faces are the mesh triangles whose outward normal lies within
PAD_CONE_DEG of their own area-weighted mean normal n (iterated from -x). The pad centre is the
point where the line through the pad faces' area-weighted centroid, along n, leaves the mesh.
The flat pad region is the set of vertices within 1 mm of the pad plane; its extents along x_S
and y_S are printed.

Units: metres, radians. Usage: python3 tools/leap_fk.py [path/to/leap_hand.toml]
"""
import math
import os
import sys
import tomllib
import xml.etree.ElementTree as ET

HERE = os.path.dirname(os.path.abspath(__file__))
ASSET = os.path.dirname(HERE)
PAD_CONE_DEG = 30.0          # faces within this angle of the pad normal form the pad
PALMAR_DIR_TIP = (-1.0, 0.0, 0.0)   # palmar side in the tip link frame (checked below)
ALONG_FINGER_TIP = (0.0, -1.0, 0.0)  # base->tip direction in the tip link frame

# ---------------------------------------------------------------- vector / rotation helpers
def add(a, b): return [x + y for x, y in zip(a, b)]
def sub(a, b): return [x - y for x, y in zip(a, b)]
def mul(s, a): return [s * x for x in a]
def dot(a, b): return sum(x * y for x, y in zip(a, b))
def cross(a, b): return [a[1]*b[2]-a[2]*b[1], a[2]*b[0]-a[0]*b[2], a[0]*b[1]-a[1]*b[0]]
def norm(a): return math.sqrt(dot(a, a))
def unit(a): n = norm(a); return [x / n for x in a]
def matmul(A, B): return [[sum(A[i][k]*B[k][j] for k in range(3)) for j in range(3)] for i in range(3)]
def matvec(A, v): return [sum(A[i][k]*v[k] for k in range(3)) for i in range(3)]
def transpose(A): return [[A[j][i] for j in range(3)] for i in range(3)]
def rpy2R(r, p, y):
    """URDF fixed-axis roll-pitch-yaw: R = Rz(yaw) Ry(pitch) Rx(roll)."""
    cr, sr, cp, sp, cy, sy = math.cos(r), math.sin(r), math.cos(p), math.sin(p), math.cos(y), math.sin(y)
    return [[cy*cp, cy*sp*sr-sy*cr, cy*sp*cr+sy*sr],
            [sy*cp, sy*sp*sr+cy*cr, sy*sp*cr-cy*sr],
            [-sp, cp*sr, cp*cr]]
def R2rpy(R):
    p = math.asin(max(-1.0, min(1.0, -R[2][0])))
    if abs(R[2][0]) < 1 - 1e-12:
        return math.atan2(R[2][1], R[2][2]), p, math.atan2(R[1][0], R[0][0])
    return 0.0, p, math.atan2(-R[0][1], R[1][1])
def axis_angle(a, q):
    x, y, z = unit(a); c, s, C = math.cos(q), math.sin(q), 1 - math.cos(q)
    return [[c+x*x*C, x*y*C-z*s, x*z*C+y*s], [y*x*C+z*s, c+y*y*C, y*z*C-x*s], [z*x*C-y*s, z*y*C+x*s, c+z*z*C]]
def compose(T1, T2): return matmul(T1[0], T2[0]), add(matvec(T1[0], T2[1]), T1[1])
def apply(T, p): return add(matvec(T[0], p), T[1])
def fl(s): return [float(c) for c in s.split()]

# ---------------------------------------------------------------- model
class Hand:
    def __init__(self, urdf_path):
        root = ET.parse(urdf_path).getroot()
        self.links = {}
        for l in root.findall('link'):
            geoms = []
            for c in l.findall('collision'):
                o = c.find('origin'); g = c.find('geometry')[0]
                To = (rpy2R(*fl(o.get('rpy'))), fl(o.get('xyz')))
                if g.tag == 'box':
                    h = [s / 2 for s in fl(g.get('size'))]
                    pts = [apply(To, [sx*h[0], sy*h[1], sz*h[2]]) for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)]
                else:
                    V, _ = load_obj(os.path.join(os.path.dirname(urdf_path), g.get('filename')))
                    pts = [apply(To, v) for v in V]
                geoms.append((c.get('name'), pts))
            m = l.find('inertial/mass')
            self.links[l.get('name')] = dict(geoms=geoms, mass=float(m.get('value')))
        self.joints = {}
        for j in root.findall('joint'):
            o = j.find('origin'); lim = j.find('limit')
            self.joints[j.get('name')] = dict(
                parent=j.find('parent').get('link'), child=j.find('child').get('link'),
                T=(rpy2R(*fl(o.get('rpy'))), fl(o.get('xyz'))), axis=fl(j.find('axis').get('xyz')),
                lower=float(lim.get('lower')), upper=float(lim.get('upper')))
        children = {j['child'] for j in self.joints.values()}
        roots = [n for n in self.links if n not in children]
        assert len(roots) == 1, roots
        self.root = roots[0]

    def fk(self, q):
        """Link frames in the root frame; q maps joint name -> angle [rad]."""
        X = {self.root: ([[1, 0, 0], [0, 1, 0], [0, 0, 1]], [0.0, 0.0, 0.0])}
        pending = dict(self.joints)
        while pending:
            for n, j in list(pending.items()):
                if j['parent'] in X:
                    X[j['child']] = compose(compose(X[j['parent']], j['T']),
                                            (axis_angle(j['axis'], q.get(n, 0.0)), [0, 0, 0]))
                    del pending[n]
        return X

    def chain(self, tip_link):
        """Joint names from the root to tip_link, base->tip."""
        by_child = {j['child']: n for n, j in self.joints.items()}
        out, l = [], tip_link
        while l in by_child:
            out.append(by_child[l]); l = self.joints[by_child[l]]['parent']
        return out[::-1]

def load_obj(path):
    V, F = [], []
    for line in open(path):
        p = line.split()
        if p and p[0] == 'v': V.append([float(c) for c in p[1:4]])
        if p and p[0] == 'f': F.append([int(c.split('/')[0]) - 1 for c in p[1:4]])
    return V, F

# ---------------------------------------------------------------- pad of a tip mesh
def pad_frame(obj_path, palmar=PALMAR_DIR_TIP, along=ALONG_FINGER_TIP):
    V, F = load_obj(obj_path)
    c = mul(1.0 / len(V), [sum(v[i] for v in V) for i in range(3)])
    faces = []
    for f in F:
        a, b, d = (V[i] for i in f)
        n2 = cross(sub(b, a), sub(d, a)); area = norm(n2) / 2
        n = unit(n2)
        if dot(n, sub(a, c)) < 0: n = mul(-1, n)   # outward (mesh is star-shaped about c)
        faces.append((area, n, mul(1/3, add(add(a, b), d)), (a, b, d)))
    # iterate: palmar seed -> cone -> area-weighted normal
    nrm = list(palmar)
    for _ in range(20):
        sel = [f for f in faces if dot(f[1], nrm) > math.cos(math.radians(PAD_CONE_DEG))]
        new = unit([sum(f[0]*f[1][i] for f in sel) for i in range(3)])
        if norm(sub(new, nrm)) < 1e-12: break
        nrm = new
    area = sum(f[0] for f in sel)
    cen = mul(1 / area, [sum(f[0]*f[2][i] for f in sel) for i in range(3)])
    # surface point: ray from the pad centroid's line through the mesh interior, along nrm
    start = add(cen, mul(-0.05, nrm))
    best = None
    for _, _, _, (a, b, d) in faces:
        t = ray_tri(start, nrm, a, b, d)
        if t is not None and (best is None or t > best): best = t
    p = add(start, mul(best, nrm))
    x = unit(sub(along, mul(dot(along, nrm), nrm)))
    y = cross(nrm, x)
    R = [[x[i], y[i], nrm[i]] for i in range(3)]
    # pad patch extent in the pad plane
    rad_rms = math.sqrt(sum(f[0]*(norm(sub(f[2], p))**2 - dot(sub(f[2], p), nrm)**2) for f in sel) / area)
    lo = [min(v[i] for v in V) for i in range(3)]; hi = [max(v[i] for v in V) for i in range(3)]
    flat = [v for v in V if dot(sub(v, p), nrm) > -0.001]
    ext = [max(dot(sub(v, p), a) for v in flat) - min(dot(sub(v, p), a) for v in flat) for a in (x, y)]
    return dict(p=p, n=nrm, R=R, rpy=R2rpy(R), area=area, r_area=math.sqrt(area / math.pi), flat_ext=ext,
                r_rms=rad_rms, nfaces=len(sel), bbox=(lo, hi), V=V, F=F)

def ray_tri(o, d, a, b, c):
    e1, e2 = sub(b, a), sub(c, a); h = cross(d, e2); det = dot(e1, h)
    if abs(det) < 1e-15: return None
    s = sub(o, a); u = dot(s, h) / det
    if u < -1e-12 or u > 1 + 1e-12: return None
    qv = cross(s, e1); v = dot(d, qv) / det
    if v < -1e-12 or u + v > 1 + 1e-12: return None
    return dot(e2, qv) / det

# ---------------------------------------------------------------- convex separation
def separation(A, B, iters=400):
    """Lower bound on the distance between the convex hulls of point sets A and B:
    max over unit d of min(d.B) - max(d.A) (equals the distance when positive)."""
    ca = mul(1/len(A), [sum(p[i] for p in A) for i in range(3)])
    cb = mul(1/len(B), [sum(p[i] for p in B) for i in range(3)])
    d = unit(sub(cb, ca)) if norm(sub(cb, ca)) > 0 else [1, 0, 0]
    best, step = -1e9, 0.5
    for k in range(iters):
        ia = max(A, key=lambda p: dot(d, p)); ib = min(B, key=lambda p: dot(d, p))
        g = dot(d, ib) - dot(d, ia)
        if g > best: best, bestd = g, d
        # subgradient of min(d.B) - max(d.A) is ib - ia
        d = unit(add(d, mul(step / (1 + k) ** 0.5, unit(sub(ib, ia)) if norm(sub(ib, ia)) > 0 else d)))
    return best

# ---------------------------------------------------------------- report
def main():
    card_path = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(ASSET), 'leap_hand.toml')
    card = tomllib.load(open(card_path, 'rb'))['hand']
    hand = Hand(os.path.join(os.path.dirname(card_path), card['urdf']))
    names = [str(i) for i in range(16)]
    def qmap(v): return dict(zip(names, v))
    print(f"root link: {hand.root}; total mass {sum(l['mass'] for l in hand.links.values()):.3f} kg")

    pads = {'tip': pad_frame(os.path.join(ASSET, 'tip.obj')),
            'thumb_tip': pad_frame(os.path.join(ASSET, 'thumb_tip.obj'))}
    for k, P in pads.items():
        lo, hi = P['bbox']
        print(f"{k}.obj: {len(P['V'])} vertices, bbox {[round(h-l, 4) for l, h in zip(lo, hi)]} m; "
              f"pad: {P['nfaces']} faces, area {P['area']*1e6:.1f} mm^2 (r_equiv {P['r_area']*1e3:.2f} mm, "
              f"r_rms {P['r_rms']*1e3:.2f} mm); flat region (1 mm) {P['flat_ext'][0]*1e3:.1f} x {P['flat_ext'][1]*1e3:.1f} mm (x_S x y_S); centre {[round(c, 5) for c in P['p']]}, "
              f"normal {[round(c, 4) for c in P['n']]}, rpy {[round(c, 4) for c in P['rpy']]}")

    fingers = card['fingers']
    for f in fingers:
        tip = f['tip_link']; mesh = 'thumb_tip' if f['name'] == 'thumb' else 'tip'
        P = pads[mesh]
        ch = hand.chain(tip)
        ok_chain = ch == [str(j) for j in f['joints']]
        dxyz = norm(sub(P['p'], f['sensor_xyz_m']))
        Rc = rpy2R(*f['sensor_rpy_rad']); dR = math.degrees(math.acos(max(-1, min(1, (sum(matmul(transpose(Rc), P['R'])[i][i] for i in range(3)) - 1) / 2))))
        print(f"finger {f['name']}: chain {ch} {'matches' if ok_chain else 'DIFFERS FROM'} card joints; "
              f"card sensor frame off by {dxyz*1e3:.3f} mm, {dR:.3f} deg")
        # palmar-side check: flexing the last joint moves the pad centre along +n
        jl = ch[-1]; X0 = hand.fk({}); X1 = hand.fk({jl: 1e-4})
        v = sub(apply(X1[tip], P['p']), apply(X0[tip], P['p']))
        print(f"   +dq on joint {jl} moves the pad along n by {dot(v, matvec(X0[tip][0], P['n']))/norm(v):+.3f} (cosine)")

    def report(label, qv):
        q = qmap(qv); X = hand.fk(q)
        for n in names:
            j = hand.joints[n]
            if not (j['lower'] - 1e-12 <= q[n] <= j['upper'] + 1e-12): print(f"  !! joint {n} = {q[n]} outside [{j['lower']}, {j['upper']}]")
        print(f"== {label}: q = {qv}")
        W = {}
        for f in fingers:
            P = pads['thumb_tip' if f['name'] == 'thumb' else 'tip']; T = X[f['tip_link']]
            W[f['name']] = (apply(T, P['p']), matvec(T[0], P['n']))
            print(f"  {f['name']:6s} pad centre {[round(c, 4) for c in W[f['name']][0]]} m, normal {[round(c, 3) for c in W[f['name']][1]]}")
        th, ix, md = W['thumb'], W['index'], W['middle']
        d_ti = norm(sub(th[0], ix[0])); d_tm = norm(sub(th[0], md[0]))
        print(f"  thumb-index pad distance {d_ti*1e3:.1f} mm, thumb-middle {d_tm*1e3:.1f} mm")
        for o in ('index', 'middle'):
            u = unit(sub(W[o][0], th[0]))
            print(f"  thumb normal . dir(thumb->{o}) = {dot(th[1], u):+.3f}; {o} normal . dir({o}->thumb) = {dot(W[o][1], mul(-1, u)):+.3f}; "
                  f"normals dot {dot(th[1], W[o][1]):+.3f}")
        # geometry: world points of every link's collision geoms
        G = {l: [(g, [apply(X[l], p) for p in pts]) for g, pts in d['geoms']] for l, d in hand.links.items()}
        tips = [f['tip_link'] for f in fingers]
        for i in range(len(tips)):
            for k in range(i + 1, len(tips)):
                A = [p for g, pts in G[tips[i]] if g.endswith('tip') for p in pts]
                B = [p for g, pts in G[tips[k]] if g.endswith('tip') for p in pts]
                s = separation(A, B)
                if s < 0.01: print(f"  tip meshes {tips[i]} / {tips[k]}: gap {s*1e3:.1f} mm")
        mind = min(separation([p for g, pts in G[tips[i]] if g.endswith('tip') for p in pts],
                              [p for g, pts in G[tips[k]] if g.endswith('tip') for p in pts])
                   for i in range(len(tips)) for k in range(i + 1, len(tips)))
        print(f"  smallest gap between any two fingertip meshes: {mind*1e3:.1f} mm")
        excl = {frozenset(p) for p in card['self_collision_exclude']}
        ls = list(hand.links)
        hits = []
        for i in range(len(ls)):
            for k in range(i + 1, len(ls)):
                if frozenset((ls[i], ls[k])) in excl: continue
                for ga, A in G[ls[i]]:
                    for gb, B in G[ls[k]]:
                        s = separation(A, B, 150)
                        if s < 0: hits.append((ls[i], ls[k], ga, gb, s))
        for h in hits: print(f"  overlap not excluded: {h[0]}/{h[1]} ({h[2]} vs {h[3]}), depth >= {-h[4]*1e3:.2f} mm (upper bound)")
        if not hits: print("  no overlap between collision geoms of non-excluded link pairs")
        return W, d_ti

    Wo, dto = report('open_posture', card['open_posture_rad'])
    Wp, dtp = report('pre_grasp_posture', card['pre_grasp_posture_rad'])
    dq = card['delta_q_grasp_rad']
    for label, q0 in (('open', card['open_posture_rad']), ('pre-grasp', card['pre_grasp_posture_rad'])):
        ds = []
        for h in (1e-3, 0.05):
            X0 = hand.fk(qmap(q0)); X1 = hand.fk(qmap([a + h*b for a, b in zip(q0, dq)]))
            def pad(X, f): P = pads['thumb_tip' if f == 'thumb' else 'tip']; t = [g for g in fingers if g['name'] == f][0]['tip_link']; return apply(X[t], P['p'])
            d0 = norm(sub(pad(X0, 'thumb'), pad(X0, 'index'))); d1 = norm(sub(pad(X1, 'thumb'), pad(X1, 'index')))
            ds.append(f"step {h}: {d0*1e3:.2f} -> {d1*1e3:.2f} mm ({(d1-d0)/h*1e3:+.1f} mm per unit step)")
        print(f"delta_q_grasp from {label}: thumb-index distance " + '; '.join(ds))

    # closing path from the pre-grasp: q(s) = pre_grasp + s * delta_q_grasp
    print("== closing path q(s) = pre_grasp + s * delta_q_grasp")
    excl = {frozenset(p) for p in card['self_collision_exclude']}
    ls = list(hand.links)
    tipl = {f['name']: f['tip_link'] for f in fingers}
    for s in (0.0, 0.25, 0.5, 0.75, 1.0):
        qv = [a + s * b for a, b in zip(card['pre_grasp_posture_rad'], dq)]
        out = [n for n, v in zip(names, qv) if not hand.joints[n]['lower'] <= v <= hand.joints[n]['upper']]
        X = hand.fk(qmap(qv))
        def padw(f): P = pads['thumb_tip' if f == 'thumb' else 'tip']; return apply(X[tipl[f]], P['p']), matvec(X[tipl[f]][0], P['n'])
        (t, nt), (i, ni), (m, nm) = padw('thumb'), padw('index'), padw('middle')
        G = {l: [(g, [apply(X[l], p) for p in pts]) for g, pts in d['geoms']] for l, d in hand.links.items()}
        tipg = lambda l: [p for g, pts in G[l] if g.endswith('tip') for p in pts]
        gap = min(separation(tipg(tipl['thumb']), tipg(tipl[f])) for f in ('index', 'middle'))
        hits = sum(1 for a in range(len(ls)) for b in range(a + 1, len(ls)) if frozenset((ls[a], ls[b])) not in excl
                   for _, A in G[ls[a]] for _, B in G[ls[b]] if separation(A, B, 150) < 0)
        print(f"  s={s:.2f}: thumb-index pad {norm(sub(t, i))*1e3:5.1f} mm, thumb to index/middle pad midpoint "
              f"{norm(sub(t, mul(0.5, add(i, m))))*1e3:5.1f} mm, normals thumb.index {dot(nt, ni):+.3f}, "
              f"thumb-tip mesh gap to index/middle {gap*1e3:5.1f} mm, non-excluded overlaps {hits}"
              + (f", outside limits {out}" if out else ""))


if __name__ == '__main__':
    main()
