// Rotors and motors of the address space (docs/osc.md): a rotor is (1, e12, e13, e23), a motor
// (1, e12, e13, e23, e1ni, e2ni, e3ni, e123ni). A rotor R = cos(θ/2) − sin(θ/2)(a₁e23 − a₂e13 + a₃e12)
// turns by θ about the unit axis a (the right-hand rule), as the unit quaternion
// q = (cos(θ/2), sin(θ/2)·a), so q = (r0, −r23, r13, −r12).

export function quatOf(r) {
  return [r[0], -r[3], r[2], -r[1]];
}

export function rotorOf(q) {
  return [q[0], -q[3], q[2], -q[1]];
}

export function normalise(q) {
  const n = Math.hypot(q[0], q[1], q[2], q[3]);
  return n > 0 ? q.map((x) => x / n) : [1, 0, 0, 0];
}

// q·p: p first, then q.
export function mul(q, p) {
  const [a, b, c, d] = q;
  const [e, f, g, h] = p;
  return [a * e - b * f - c * g - d * h, a * f + b * e + c * h - d * g, a * g - b * h + c * e + d * f, a * h + b * g - c * f + d * e];
}

// θ about the unit axis.
export function turn(axis, angle) {
  const s = Math.sin(angle / 2);
  return [Math.cos(angle / 2), axis[0] * s, axis[1] * s, axis[2] * s];
}

// v turned by q (q v q̃).
export function rotate(q, v) {
  const [w, x, y, z] = q;
  const tx = 2 * (y * v[2] - z * v[1]);
  const ty = 2 * (z * v[0] - x * v[2]);
  const tz = 2 * (x * v[1] - y * v[0]);
  return [v[0] + w * tx + (y * tz - z * ty), v[1] + w * ty + (z * tx - x * tz), v[2] + w * tz + (x * ty - y * tx)];
}

// The motor M = T R with T = 1 − ½ t ni: M's rotor part is R and its ni part −½ (t R) ni, where
// t R = e1(t₁r0 − t₂r12 − t₃r13) + e2(t₂r0 + t₁r12 − t₃r23) + e3(t₃r0 + t₁r13 + t₂r23) + e123(t₁r23 − t₂r13 + t₃r12).
export function motor(r, t) {
  const [r0, r12, r13, r23] = r;
  const v = [
    t[0] * r0 - t[1] * r12 - t[2] * r13,
    t[1] * r0 + t[0] * r12 - t[2] * r23,
    t[2] * r0 + t[0] * r13 + t[1] * r23,
    t[0] * r23 - t[1] * r13 + t[2] * r12,
  ];
  return [r0, r12, r13, r23, -v[0] / 2, -v[1] / 2, -v[2] / 2, -v[3] / 2];
}

// The translation t of a motor: v = −2·(its ni part) is A(R)·t with orthonormal columns for a unit R,
// so t = Aᵀ v.
export function translation(m) {
  const [r0, r12, r13, r23] = m;
  const v = [-2 * m[4], -2 * m[5], -2 * m[6], -2 * m[7]];
  return [
    r0 * v[0] + r12 * v[1] + r13 * v[2] + r23 * v[3],
    -r12 * v[0] + r0 * v[1] + r23 * v[2] - r13 * v[3],
    -r13 * v[0] - r23 * v[1] + r0 * v[2] + r12 * v[3],
  ];
}
