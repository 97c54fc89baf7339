#!/usr/bin/env python3
"""Check the Plug-in Gait (Nexus 2.6.1) head size s_head (the HED bone length, "head scale").

Rule:  s_head = 2 * ( mean over ALL frames of the trial of |LFHD - RFHD|  -  marker diameter )
       with marker diameter 14 mm (2 * the 7 mm radius used everywhere else).

Usage: python3 head_size.py
  prints, for Movement_trial.c3d and Static_trial.c3d, Vicon's s (= |HEDA - HEDO|, per frame),
  the rule's value and the competing candidates, then the max |ours - Vicon| of the head bone
  points HEDO/HEDA/HEDL/HEDP over all frames when the rule's s is used.
Standard library only; uses ../upper_body/upper_body_proto.py (head frame) and ../c3dlite.py.
"""
import os
import statistics as st
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, '..', 'upper_body'))
from upper_body_proto import Trial, upper_body, bones, vsk_params, sub, add, sc, norm, DATA  # noqa: E402

MD = 14.0   # marker diameter (mm)


def head_size(t, frames=None):
    frames = range(t.nf) if frames is None else frames
    return 2.0 * (st.fmean(norm(sub(t.get(f, 'LFHD'), t.get(f, 'RFHD'))) for f in frames) - MD)


def main():
    S = vsk_params(DATA + 'Test.vsk')
    for name in ('Movement_trial.c3d', 'Static_trial.c3d'):
        t = Trial(name)
        sv = [norm(sub(t.get(f, 'HEDA'), t.get(f, 'HEDO'))) for f in range(t.nf)]
        s_vic = st.fmean(sv)
        d = [norm(sub(t.get(f, 'LFHD'), t.get(f, 'RFHD'))) for f in range(t.nf)]
        meanpos = lambda m: [st.fmean(t.get(f, m)[k] for f in range(t.nf)) for k in range(3)]
        s = head_size(t)
        print('%s  (%d frames)' % (name, t.nf))
        print('  Vicon |HEDA-HEDO|: mean %.5f  per-frame range %.5f .. %.5f (float32 storage)'
              % (s_vic, min(sv), max(sv)))
        cands = [
            ('RULE 2*(mean_f|LFHD-RFHD| - 14)', s),
            ('2*(|mean LFHD - mean RFHD| - 14)  (pyCGM2 static style)',
             2 * (norm(sub(meanpos('LFHD'), meanpos('RFHD'))) - MD)),
            ('2*(median_f|LFHD-RFHD| - 14)', 2 * (st.median(d) - MD)),
            ('2*(|LFHD-RFHD|(first frame) - 14)', 2 * (d[0] - MD)),
            ('2*(|LFHD-RFHD|(last frame) - 14)', 2 * (d[-1] - MD)),
            ('2*(mean over frames 1..n-2 - 14)', head_size(t, range(1, t.nf - 1))),
            ('2*(mean_f|LFHD-RFHD| - 7)  (radius, not diameter)', 2 * (st.fmean(d) - 7.0)),
            ('2*mean_f|LFHD-RFHD|  (guide: "2 x distance between temples")', 2 * st.fmean(d)),
        ]
        for lab_, v in cands:
            print('  %-62s %10.5f   err vs mean %.2e   max per-frame err %.2e'
                  % (lab_, v, v - s_vic, max(abs(v - x) for x in sv)))
        # head bone points with the rule's s
        emax = {'HEDO': 0.0, 'HEDA': 0.0, 'HEDL': 0.0, 'HEDP': 0.0}
        for f in range(t.nf):
            o = upper_body(t, f, S)
            HO, R, L = bones(o, s)['HED']
            ours = {'HEDO': HO, 'HEDA': add(HO, sc(L, R[0])), 'HEDL': add(HO, sc(L, R[1])),
                    'HEDP': add(HO, sc(L, R[2]))}
            for k, p in ours.items():
                emax[k] = max(emax[k], max(abs(c) for c in sub(p, t.get(f, k))))
        print('  bone points with the rule, max |ours - Vicon| per component (mm): '
              + '  '.join('%s %.1e' % kv for kv in emax.items()))
        print('  head COM offset 0.52*s = %.4f mm (fitted in ../segments_com: 80.667 for Movement)' % (0.52 * s))


if __name__ == '__main__':
    main()
