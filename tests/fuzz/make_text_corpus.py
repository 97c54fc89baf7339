#!/usr/bin/env python3
"""Makes the seed corpus of fuzz_text (tests/fuzz/corpus_text): one small valid input for each
parser, its first byte the parser's number in fuzz_text.cpp (0 TRC, 1 CSV trial, 2 CSV table,
3 Vicon CSV, 4 MOT, 5 VSK, 6 gom model JSON, 7 norms JSON, 8 Vicon .gcd, 9 norms CSV, 10 subject
JSON, 11 camera JSON, 12 binary PGM). The JSON seeds come from the repository's own files
(tests/data); the rest are written here. Run from anywhere: python3 tests/fuzz/make_text_corpus.py"""
import os

HERE = os.path.dirname(os.path.abspath(__file__))
DATA = os.path.join(HERE, "..", "data")
OUT = os.path.join(HERE, "corpus_text")

TRC = ("PathFileType\t4\t(X/Y/Z)\twalk.trc\n"
       "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\tOrigDataRate\tOrigDataStartFrame\t"
       "OrigNumFrames\n60\t60\t3\t2\tmm\t60\t12\t3\n"
       "Frame#\tTime\tLASI\t\t\tRASI\t\t\n\t\tX1\tY1\tZ1\tX2\tY2\tZ2\n\n"
       "12\t0\t500\t250\t1000\t-500\t125\t1000\n"
       "13\t0.016667\t\t\t\t-500\t125\t1500\n"
       "14\t0.033333\t750\tNaN\t1000\t-250\t500\t2000\n")
CSV_TRIAL = ("frame,time,LASI_X,LASI_Y,LASI_Z,RASI_X,RASI_Y,RASI_Z\n"
             "1,0,1,2,3,4,5,6\n2,0.01,1.5,2,3,,,\n3,0.02,2,2,3,4,5,7\n")
CSV_TABLE = "a,b,\"c,d\"\n1,2,3\nNaN,-1e300,0.5\n"
VICON = ("Devices\r\n200,,,\r\n,,Plate,\r\nFrame,Sub Frame,Fx,Fz\r\n,,N,N\r\n10,0,1,2\r\n"
         "10,1,3,4\r\n11,0,5,6\r\n11,1,7,8\r\n\r\nTrajectories\r\n100\r\n"
         ",,Sub:LASI,,,Sub:RASI,,\r\nFrame,Sub Frame,X,Y,Z,X,Y,Z\r\n,,mm,mm,mm,mm,mm,mm\r\n"
         "10,0,500,250,1500,,,\r\n11,0,750,-125,2000,1,2,3\r\n")
MOT = ("walk\nversion=1\nnRows=2\nnColumns=3\ninDegrees=yes\nendheader\n"
       "time\thip_flexion_r\tknee_angle_r\n0\t10\t20\n0.01\t11\t21\n")
GCD = "#!DST file\n!FIRST_NAME Normal\n!Cadence 112\n!KneeFlexExt\n" + "".join(
    "%d %g\n" % (t, 0.5 * t) for t in range(51)) + "!KneeFlexExtMoment\n" + "0.25\t0.125\n" * 51
NORMS_CSV = "variable,percent,mean,sd\n" + "".join(
    "LKneeAngles_X,%d,%g,5\n" % (p, 0.5 * p) for p in range(0, 101, 2))
PGM = b"P5\n# c\n4 2\n65535\n" + bytes(range(16))
NORMS_JSON = ('{"format": "gaitkin-norms", "version": 1, "points": 3, "source": "seed",'
              ' "subjects": 1, "trials": 2, "cycles": 4, "variables": {"LKneeAngles_X":'
              ' {"unit": "deg", "mean": [1, 2, 3], "sd": [0.5, 0.5, 0.5], "n": [4, 4, 4]}},'
              ' "spatiotemporal": {"cadence": {"mean": 110, "sd": 8, "n": 4}}}')
CAMERA_JSON = ('{"fx": 365.5, "fy": 365.5, "cx": 256.2, "cy": 208.1, "skew": 0, "k1": 0.09,'
               ' "k2": -0.27, "k3": 0.09, "p1": 0, "p2": 0, "width": 512, "height": 424}')


def vsk():
    text = open(os.path.join(DATA, "vicon-pig", "Test.vsk"), encoding="utf-8").read()
    # the subject parameters only: the labelling skeleton after them is most of the file
    end = text.index("</Parameters>") + len("</Parameters>")
    return text[:end] + "\n</KinematicModel>\n"


def read(*rel):
    return open(os.path.join(DATA, *rel), "rb").read()


def main():
    os.makedirs(OUT, exist_ok=True)
    seeds = [
        (0, "trc", TRC.encode()),
        (1, "csv_trial", CSV_TRIAL.encode()),
        (2, "csv_table", CSV_TABLE.encode()),
        (3, "vicon_csv", VICON.encode()),
        (4, "mot", MOT.encode()),
        (5, "vsk", vsk().encode()),
        (6, "model_json", read("synthetic", "clean", "model.json")),
        (7, "norms_json", NORMS_JSON.encode()),
        (8, "gcd", GCD.encode()),
        (9, "norms_csv", NORMS_CSV.encode()),
        (10, "subject_json", read("kinect", "walk", "subject.json")),
        (11, "camera_json", CAMERA_JSON.encode()),
        (12, "pgm", PGM),
    ]
    for sel, name, body in seeds:
        open(os.path.join(OUT, "%02d_%s" % (sel, name)), "wb").write(bytes([sel]) + body)


if __name__ == "__main__":
    main()
