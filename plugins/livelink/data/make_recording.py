#!/usr/bin/env python3
"""Writes smile_recording.hex: 30 Live Link Face packets (one hex line each),
built with struct from the published layout (PyLiveLinkFace / LLV notes), not
with facsrig's encoder: version 6, device id, subject, frame time, 61 floats,
all big-endian. The face smiles (MouthSmile 0 -> 0.8), opens the jaw
(JawOpen 0 -> 0.56), raises the inner brows (BrowInnerUp 0 -> 0.4) and turns
the head (HeadYaw 0 -> 0.2 rad)."""
import struct

NAMES = ("EyeBlinkLeft EyeLookDownLeft EyeLookInLeft EyeLookOutLeft EyeLookUpLeft EyeSquintLeft EyeWideLeft "
         "EyeBlinkRight EyeLookDownRight EyeLookInRight EyeLookOutRight EyeLookUpRight EyeSquintRight EyeWideRight "
         "JawForward JawLeft JawRight JawOpen MouthClose MouthFunnel MouthPucker MouthLeft MouthRight "
         "MouthSmileLeft MouthSmileRight MouthFrownLeft MouthFrownRight MouthDimpleLeft MouthDimpleRight "
         "MouthStretchLeft MouthStretchRight MouthRollLower MouthRollUpper MouthShrugLower MouthShrugUpper "
         "MouthPressLeft MouthPressRight MouthLowerDownLeft MouthLowerDownRight MouthUpperUpLeft MouthUpperUpRight "
         "BrowDownLeft BrowDownRight BrowInnerUp BrowOuterUpLeft BrowOuterUpRight CheekPuff CheekSquintLeft "
         "CheekSquintRight NoseSneerLeft NoseSneerRight TongueOut HeadYaw HeadPitch HeadRoll "
         "LeftEyeYaw LeftEyePitch LeftEyeRoll RightEyeYaw RightEyePitch RightEyeRoll").split()
assert len(NAMES) == 61

def packet(frame, values):
    device = b"0E2C5A3B-7F1D-4C8E-9A6B-112233445566"
    subject = b"iPhoneRecorded"
    out = struct.pack(">B", 6)
    out += struct.pack(">I", len(device)) + device
    out += struct.pack(">I", len(subject)) + subject
    out += struct.pack(">ifii", frame, 0.0, 60, 1)
    out += struct.pack(">B", 61)
    out += struct.pack(">61f", *[values.get(n, 0.0) for n in NAMES])
    return out

with open("smile_recording.hex", "w") as f:
    for k in range(30):
        s = k / 29
        v = {"MouthSmileLeft": 0.8 * s, "MouthSmileRight": 0.8 * s, "JawOpen": 0.56 * s,
             "BrowInnerUp": 0.4 * s, "HeadYaw": 0.2 * s}
        f.write(packet(1000 + k, v).hex() + "\n")
