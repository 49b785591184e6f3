#!/usr/bin/env python3
"""Writes a synthetic but physically plausible voyage as an .lcmlog, to try `bargepilot analyze`
and the plots without running the stack (and as a fixture for the plotting script).

    PYTHONPATH=<build>/lcmtypes synthetic_voyage.py OUT.lcmlog [--geojson CHART.geojson]

Own ship: first-order Nomoto yaw (T = 8 s, K = 0.08 1/s per rad, ../shared/reference/autobarge_vessel.md §6 orders of
magnitude) steered by a PD heading controller on LOS guidance (look-ahead 150 m) along a canal with
two bends; a head-on target on the last leg makes it offset 20 deg to starboard (mode "colav").
All channels of lcmtypes/ are written at plausible rates, plus an LCM_SELF_TEST event.
--geojson writes a matching WGS84 chart (canal water, banks as land) for --chart.
"""
from __future__ import annotations

import argparse
import json
import math
import sys

import lcm
from bargepilot import (actuator_cmd_t, autopilot_status_t, heartbeat_t, route_request_t, route_t,
                        sim_clock_t, target_list_t, target_t, vessel_state_t, waypoint_t)

ORIGIN = (51.05, 3.72)
R_EARTH = 6378137.0
ROUTE = [(0.0, 0.0), (800.0, 0.0), (1200.0, 300.0), (2200.0, 300.0)]


def to_geo(n: float, e: float) -> tuple[float, float]:
    lat0 = math.radians(ORIGIN[0])
    return ORIGIN[0] + math.degrees(n / R_EARTH), ORIGIN[1] + math.degrees(e / (R_EARTH * math.cos(lat0)))


def wrap(a: float) -> float:
    return (a + math.pi) % (2 * math.pi) - math.pi


def main(argv: list[str]) -> int:
    p = argparse.ArgumentParser()
    p.add_argument("out")
    p.add_argument("--geojson")
    a = p.parse_args(argv)
    log = lcm.EventLog(a.out, "w", overwrite=True)

    def put(channel: str, msg, utime: int) -> None:
        log.write_event(utime, channel, msg.encode())

    log.write_event(0, "LCM_SELF_TEST", b"lcm self test")
    req = route_request_t()
    req.draught_m, req.beam_m, req.air_draught_m, req.speed_m_s, req.method = 2.5, 5.05, 5.0, 3.0, "graph"
    put("ROUTE_REQUEST", req, 0)
    rt = route_t()
    rt.status, rt.request_id = "ok", 0
    for n, e in ROUTE:
        w = waypoint_t()
        w.north_m, w.east_m = n, e
        w.lat_deg, w.lon_deg = to_geo(n, e)
        w.speed_m_s, w.charted_depth_m = 3.0, 5.0
        rt.waypoints.append(w)
    rt.num_waypoints = len(rt.waypoints)
    rt.length_m = sum(math.dist(ROUTE[i], ROUTE[i + 1]) for i in range(len(ROUTE) - 1))
    put("ROUTE", rt, 100000)

    dt, T, K = 0.1, 8.0, 0.08
    n = e = 0.0
    psi, r, delta, rpm, u = 0.0, 0.0, 0.0, 200.0, 2.0
    tn, te, tpsi, tu = 2900.0, 306.0, math.pi, 2.5
    leg, misses = 0, 0
    for k in range(0, 12000):
        t = k * dt
        us = int(round(t * 1e6))
        # LOS guidance on the active leg; switch when past the next waypoint's normal.
        (an, ae), (bn, be) = ROUTE[leg], ROUTE[leg + 1]
        alpha = math.atan2(be - ae, bn - an)
        along = (n - an) * math.cos(alpha) + (e - ae) * math.sin(alpha)
        if along > math.dist(ROUTE[leg], ROUTE[leg + 1]) and leg + 2 < len(ROUTE):
            leg += 1
            continue
        xte = -(n - an) * math.sin(alpha) + (e - ae) * math.cos(alpha)  # + = starboard of track
        chi_d = wrap(alpha + math.atan2(-xte, 150.0))
        dist_t = math.hypot(tn - n, te - e)
        bearing = wrap(math.atan2(te - e, tn - n) - psi)
        colav = dist_t < 450 and abs(bearing) < math.radians(60) and leg == 2
        offset = math.radians(20) if colav else 0.0
        psi_d = wrap(chi_d + offset)
        arrived = leg == len(ROUTE) - 2 and math.dist((n, e), ROUTE[-1]) < 20.0
        # PD heading control with rudder rate 5 deg/s and +-35 deg limits.
        dcmd = max(-math.radians(35), min(math.radians(35), 2.0 * wrap(psi_d - psi) - 12.0 * r))
        if arrived:
            dcmd = 0.0
        delta += max(-math.radians(5) * dt, min(math.radians(5) * dt, dcmd - delta))
        rpm_cmd = 0.0 if arrived else (160.0 if colav else 250.0)
        rpm += max(-50 * dt, min(50 * dt, rpm_cmd - rpm))
        u += dt * (3.0 * rpm / 250.0 - u) / 20.0
        r += dt * (K * delta * u / 3.0 - r) / T
        psi = wrap(psi + r * dt)
        sway = -0.6 * r * 10  # drift angle in turns
        n += dt * (u * math.cos(psi) - sway * math.sin(psi))
        e += dt * (u * math.sin(psi) + sway * math.cos(psi))
        tn += dt * tu * math.cos(tpsi)
        te += dt * tu * math.sin(tpsi)

        vs = vessel_state_t()
        vs.utime, vs.seq, vs.vessel_id = us, k, "own"
        vs.north_m, vs.east_m = n, e
        vs.lat_deg, vs.lon_deg = to_geo(n, e)
        vs.heading_rad = psi
        vs.course_rad = wrap(math.atan2(u * math.sin(psi) + sway * math.cos(psi), u * math.cos(psi) - sway * math.sin(psi)))
        vs.sog_m_s = math.hypot(u, sway)
        vs.stw_m_s = vs.sog_m_s
        vs.u_m_s, vs.v_m_s, vs.r_rad_s = u, sway, r
        vs.rudder_rad, vs.propeller_rpm = delta, rpm
        vs.water_depth_m = 3.4 if 900 < n < 1100 else 5.0
        put("VESSEL_STATE", vs, us)
        clk = sim_clock_t()
        clk.utime, clk.seq, clk.tick_period_us = us, k, 100000
        put("SIM_CLOCK", clk, us)
        st = autopilot_status_t()
        st.utime, st.seq = us, k
        st.mode = "arrived" if arrived else ("colav" if colav else "track")
        st.active_waypoint = leg + 1
        st.course_ref_rad, st.heading_ref_rad, st.speed_ref_m_s = chi_d, psi_d, 0.0 if arrived else (1.9 if colav else 3.0)
        st.cross_track_error_m = xte
        st.colav_course_offset_rad, st.colav_speed_factor = offset, 0.6 if colav else 1.0
        st.cycle_time_ms = 0.6 + 0.3 * math.sin(k * 0.37) ** 2 + (11.0 if k == 4321 else 0.0)
        misses += 1 if k == 4321 else 0
        st.deadline_misses, st.controller = misses, "pid"
        put("AUTOPILOT_STATUS", st, us)
        cmd = actuator_cmd_t()
        cmd.utime, cmd.seq, cmd.sender, cmd.mode = us, k, "autopilot", st.mode
        cmd.rudder_rad, cmd.propeller_rpm = dcmd, rpm_cmd
        put("ACTUATOR_CMD", cmd, us)
        if k % 10 == 0:
            tl = target_list_t()
            tl.utime, tl.seq = us, k // 10
            tg = target_t()
            tg.id, tg.north_m, tg.east_m = "t1", tn, te
            tg.lat_deg, tg.lon_deg = to_geo(tn, te)
            tg.course_rad = tg.heading_rad = tpsi
            tg.sog_m_s, tg.length_m, tg.beam_m, tg.report_utime = tu, 38.5, 5.05, us
            tl.targets, tl.num_targets = [tg], 1
            put("TARGETS", tl, us)
            for proc in ("plant", "planner", "autopilot"):
                hb = heartbeat_t()
                hb.utime, hb.seq, hb.process, hb.state, hb.uptime_s = us, k // 10, proc, "running", t
                put("HEARTBEAT", hb, us)
        if arrived and st.mode == "arrived" and k % 10 == 9:
            break
    log.close()

    if a.geojson:
        feats = []

        def poly(points, props):
            ring = [[to_geo(nn, ee)[1], to_geo(nn, ee)[0]] for nn, ee in points]
            ring.append(ring[0])
            feats.append({"type": "Feature", "properties": props, "geometry": {"type": "Polygon", "coordinates": [ring]}})

        half = 45.0
        for (an, ae), (bn, be) in zip(ROUTE, ROUTE[1:]):
            al = math.atan2(be - ae, bn - an)
            sn, se = -math.sin(al) * half, math.cos(al) * half
            ext = 40.0
            a2 = (an - ext * math.cos(al), ae - ext * math.sin(al))
            b2 = (bn + ext * math.cos(al), be + ext * math.sin(al))
            poly([(a2[0] + sn, a2[1] + se), (b2[0] + sn, b2[1] + se), (b2[0] - sn, b2[1] - se), (a2[0] - sn, a2[1] - se)],
                 {"object_class": "DEPARE", "drval1": 5.0, "drval2": 6.0})
        poly([(880, -60), (1120, -60), (1120, 260), (880, 260)], {"object_class": "DEPARE", "drval1": 3.4, "drval2": 4.0})
        poly([(-100, 60), (820, 60), (1180, 350), (3000, 350), (3000, 700), (-100, 700)], {"object_class": "LNDARE"})
        poly([(-100, -60), (760, -60), (1220, 250), (3000, 250), (3000, -400), (-100, -400)], {"object_class": "LNDARE"})
        with open(a.geojson, "w") as f:
            json.dump({"type": "FeatureCollection", "features": feats}, f)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
