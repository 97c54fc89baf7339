#!/usr/bin/env python3
"""Thorax C7' study (Vicon Nexus 2.6.1 Plug-in Gait): which rule gives the neck joint / top of the
thorax length C7', fixed in the thorax frame TRX?  Standard library only; about 10 s.

  python3 c7_candidates.py

1. Static_trial: does it hold CentreOfMass (a second, independent fit)?
2. Movement_trial: re-fit of the thorax COM (constant in TRX) -> C7' = (COM - 0.63 L5')/0.37.
3. Candidate rules for C7': distance to the fitted C7', distance to the neck-moment fit, and the
   max whole-body CentreOfMass error they give (all other segments as in ../segments_com).
4. By-product: the head size s_head of ../segments_com and ../upper_body.
See method.md.
"""
import math
from common import *
import comfit

NECK_FIT = [-133.52, -6.26, -106.70]     # neck-moment fit, ../segments_com/method.md Q3


def main():
    # ---------------------------------------------------------------- 1. static trial
    st = T('Static_trial')
    print('=== 1. Static_trial outputs ===')
    print('CentreOfMass in Static_trial: %s; any Force/Moment/Power output: %s' % (
        st.has('CentreOfMass'),
        any(l.endswith(('Force', 'Moment', 'Power')) for l in st.c['labels'])))
    print('-> no second COM fit is possible; the static trial holds only kinematic outputs and bones.')

    # ---------------------------------------------------------------- 2. movement fit
    print()
    print('=== 2. Movement_trial: thorax COM fit ===')
    md, loc = comfit.thorax_local_series(DATA + 'Movement_trial.c3d')
    com = sc(1.0 / len(loc), [sum(c) for c in zip(*loc)])
    print('thorax COM in TRX %s, per-frame spread %.1e mm' % (fmt(com, 4), max(nrm(sub(x, com)) for x in loc)))
    L5 = md.L5_trx
    c7fit = sc(1 / 0.37, sub(com, sc(0.63, L5)))
    print("L5' = trial mean of L5 in TRX %s;  C7' = %s" % (fmt(L5, 4), fmt(c7fit, 4)))
    Lt = nrm(sub(c7fit, L5))
    print("thorax length |C7'-L5'| = %.4f mm  (0.24 x Height 1679 = %.4f: a coincidence to 0.015 mm, "
          "which fixes no direction)" % (Lt, 0.24 * 1679))

    # ---------------------------------------------------------------- 3. candidates
    t = T('Movement_trial')
    nf = t.nf
    R = lambda i: t.R('TRX', i)
    def mean_of(fn): return t.mean_loc('TRX', fn)
    C7 = lambda i: t.P('C7', i)
    def off(fn_dir, k):
        return mean_of(lambda i: add(C7(i), sc(k, unit(fn_dir(i)))))
    c7m = mean_of(C7)
    A = lambda i: R(i)[0]
    Lx = lambda i: R(i)[1]
    Px = lambda i: R(i)[2]
    Fh = lambda i: mid(t.P('LFHD', i), t.P('RFHD', i))
    Bh = lambda i: mid(t.P('LBHD', i), t.P('RBHD', i))
    Hc = lambda i: mid(Fh(i), Bh(i))
    cands = []
    cands.append(('trial mean of C7 in TRX', c7m))
    for nm, fn in (('A (fwd)', A), ('L (right)', Lx), ('P (down)', Px)):
        for k in (7, -7):
            cands.append(('mean(C7 %+d %s)' % (k, nm), off(fn, k)))
    cands.append(('pyCGM2 motion: mean(C7 - 7.35 A)  [cgm.py _thorax_motion]', off(A, -7.35)))
    cands.append(('pyCGM2 calibration sign: mean(C7 + 7.35 A)', off(A, 7.35)))
    # cadop/pyCGM findL5_Thorax: C7 +- 7 along the thorax y, sign by the sign of the global y of C7
    # (its y is the documented left axis = -L)
    cands.append(('pyCGM findL5_Thorax: C7 -/+ 7 y_left by sign of C7 global y',
                  mean_of(lambda i: add(C7(i), sc(7 if C7(i)[1] >= 0 else -7, sc(-1, Lx(i)))))))
    for nm, fn in (('head centre', Hc), ('back-head midpoint', Bh), ('HEDO', lambda i: t.P('HEDO', i)),
                   ('CLAV', lambda i: t.P('CLAV', i)), ('T10', lambda i: t.P('T10', i))):
        cands.append(('mean(C7 + 7 toward %s)' % nm, off(lambda i, fn=fn: sub(fn(i), C7(i)), 7)))
    for ax, nm in enumerate('XYZ'):
        e = [0.0, 0.0, 0.0]; e[ax] = 1.0
        for k in (7, -7):
            cands.append(('mean(C7 %+d lab %s)' % (k, nm), off(lambda i, e=e: e, k)))
    for ax, nm in enumerate('ALP'):
        for k in (7, -7):
            cands.append(('mean(C7 %+d HED %s)' % (k, nm), off(lambda i, ax=ax: t.R('HED', i)[ax], k)))
            cands.append(('mean(C7 %+d PEL %s)' % (k, nm), off(lambda i, ax=ax: t.R('PEL', i)[ax], k)))
    # C7 mean in the head frame, carried rigidly by the head, averaged in TRX
    c7h = t.mean_loc('HED', C7)
    cands.append(('C7 rigid in HED (its HED mean), averaged in TRX', mean_of(lambda i: t.glob('HED', i, c7h))))
    # static-trial C7 in the static TRX
    st_c7 = st.mean_loc('TRX', lambda i: st.P('C7', i))
    cands.append(('Static_trial mean of C7 in its TRX', st_c7))
    cands.append(('Static_trial mean of C7 in TRX + 7 A', add(st_c7, [7, 0, 0])))
    cands.append(('Static_trial mean of C7 in TRX - 7 A', add(st_c7, [-7, 0, 0])))
    # frame averaged globally: R_mean^T (mean C7 - mean TRXO)  (mean of axes, re-orthonormalised)
    ax = [unit(sc(1.0 / nf, [sum(c) for c in zip(*[R(i)[k] for i in range(nf)])])) for k in range(3)]
    z = unit(cross(ax[0], ax[1])); y = unit(cross(z, ax[0]))
    Rm = [ax[0], y, z]
    g = sc(1.0 / nf, [sum(c) for c in zip(*[sub(C7(i), t.P('TRXO', i)) for i in range(nf)])])
    cands.append(('mean axes: Rmean^T mean(C7 - TRXO)', to_loc(Rm, g)))
    # median / subsets
    v = [t.loc('TRX', i, C7(i)) for i in range(nf)]
    med = [sorted(x[k] for x in v)[nf // 2] for k in range(3)]
    cands.append(('median of C7 in TRX', med))
    cands.append(('mean of C7 in TRX, kinetic frames 699-1013', sc(1.0 / (nf - 8), [sum(c) for c in zip(*v[4:-4])])))
    # best unconstrained direction from a brute force of all point pairs (brute1.py): not a rule
    cands.append(('[brute force, k free] mean(C7 - 8.07 unit(RSJC - C7))',
                  off(lambda i: sub(t.P('RCLO', i), C7(i)), -8.071)))

    def body_err(c7c):
        cl = lerp(c7c, L5, 0.63)
        e = 0.0
        for i in range(md.nf):
            c = md.body_com(i, thorax=lambda j: md.glob('TRX', j, cl))
            e = max(e, nrm(sub(c, md.P('CentreOfMass', i))))
        return e

    print()
    print("=== 3. candidate rules for C7' (TRX axes A, L, P from TRXO; mm) ===")
    print("fitted C7' %s;  neck-moment fit %s" % (fmt(c7fit), fmt(NECK_FIT, 2)))
    rows = []
    for name, p in cands:
        rows.append((nrm(sub(p, c7fit)), name, p))
    rows.sort()
    print('%-62s %-28s %8s %8s %9s' % ('candidate', "C7' candidate", "|dC7'|", 'to neck', 'COM err'))
    for dn, name, p in rows:
        print('%-62s %-28s %8.2f %8.2f %9.3f' % (name, fmt(p, 2), dn, nrm(sub(p, NECK_FIT)), body_err(p)))
    print('(COM err = max over 323 frames of |whole-body COM - Vicon CentreOfMass|; with the fitted C7\' '
          'it is %.1e mm.  A C7\' error dC7\' moves the body COM by 0.355*0.37*dC7\' = 0.131 dC7\'.)' % body_err(c7fit))

    # ---------------------------------------------------------------- 4. head size
    print()
    print('=== 4. by-product: head size s_head = 2 (trial mean |LFHD - RFHD| - 14) ===')
    for name in ('Movement_trial', 'Static_trial'):
        tt = t if name == 'Movement_trial' else st
        s = sum(nrm(sub(tt.P('HEDP', i), tt.P('HEDO', i))) for i in range(tt.nf)) / tt.nf
        w = sum(nrm(sub(tt.P('LFHD', i), tt.P('RFHD', i))) for i in range(tt.nf)) / tt.nf
        e = max(abs(nrm(sub(tt.P('HEDP', i), tt.P('HEDO', i))) - 2 * (w - 14)) for i in range(tt.nf))
        print('%-15s Vicon |HEDP-HEDO| mean %.5f   2(mean|LFHD-RFHD| - 14) = %.5f   max per-frame diff %.1e' % (
            name, s, 2 * (w - 14), e))


if __name__ == '__main__':
    main()
