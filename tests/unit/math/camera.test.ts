import fc from 'fast-check';
import { mat4 as glMat4 } from 'gl-matrix';
import { Matrix4, PerspectiveCamera, Vector3 } from 'three';
import { describe, expect, it } from 'vitest';
import {
  cameraFactors,
  cameraFrame,
  cameraMatrix,
  cameraPlacementFactors,
  cameraPosition,
  lookAtFrame,
  lookAtFrameFixed,
  lookAtMatrix,
  openGLView,
} from '../../../src/math/camera';
import { fromRows, invert, multiply, product, transformPoint } from '../../../src/math/mat4';
import type { Mat4, Vec3 } from '../../../src/math/types';
import { cross, dot, length, scale } from '../../../src/math/vec3';

const PI = Math.PI;
// fc.double spreads its values evenly over the REPRESENTABLE doubles, so most of its draws are
// tiny (1e-300) or at the bounds; geometry wants the interval covered evenly as well. `real`
// mixes both: 4 draws in 5 uniform over [min, max], 1 in 5 from fc.double (extremes, subnormals).
const real = (min: number, max: number) =>
  fc.oneof(
    { arbitrary: fc.noBias(fc.integer({ min: 0, max: 2 ** 30 })).map((k) => min + ((max - min) * k) / 2 ** 30), weight: 4 },
    { arbitrary: fc.double({ min, max, noNaN: true }), weight: 1 },
  );
const rhoArb = real(0.1, 100);
const thetaArb = real(-2 * PI, 2 * PI);
const phiArb = real(0, PI);
// Strictly inside (0, π), away from the poles where N ∥ k leaves the look-at U undefined.
const phiInsideArb = real(1e-3, PI - 1e-3);
const coordArb = real(-50, 50);
const pointArb = fc.tuple(coordArb, coordArb, coordArb);

// Absolute tolerance for entries of size up to ρ: a few ulps of ρ (the translation column), at
// least a few ulps of 1 (the rotation block).
const tolFor = (rho: number, ulps = 8) => ulps * Number.EPSILON * Math.max(1, rho);

// Rows of a matrix as the three.js Matrix4 stores them (elements is column-major, like ours).
const fromThree = (m: Matrix4): Mat4 => Float64Array.from(m.elements);

// The slide's closed form, typed in again here from the slide "Matrice de Caméra" so the test
// does not reuse the code under test.
function slideClosedForm(rho: number, t: number, p: number): Mat4 {
  return fromRows([
    [-Math.sin(t), Math.cos(t), 0, 0],
    [-Math.cos(p) * Math.cos(t), -Math.cos(p) * Math.sin(t), Math.sin(p), 0],
    [-Math.sin(p) * Math.cos(t), -Math.sin(p) * Math.sin(t), -Math.cos(p), rho],
    [0, 0, 0, 1],
  ]);
}

function expectOrthonormal(U: Vec3, V: Vec3, N: Vec3, tol = 1e-15 * 4): void {
  expect([length(U), length(V), length(N)]).toBeCloseToArray([1, 1, 1], tol);
  expect([dot(U, V), dot(U, N), dot(V, N)]).toBeCloseToArray([0, 0, 0], tol);
}

describe('cameraPosition', () => {
  it('matches three.js Vector3.setFromSphericalCoords (its y-up spherical, axes renamed to z-up)', () => {
    // three.js: setFromSphericalCoords(r, phi, theta) = (r sinφ sinθ, r cosφ, r sinφ cosθ) with y up.
    // Renaming three's (z, x, y) to our (x, y, z) with θ_three = θ gives ρ(sinφcosθ, sinφsinθ, cosφ).
    fc.assert(
      fc.property(rhoArb, thetaArb, phiArb, (rho, theta, phi) => {
        const v = new Vector3().setFromSphericalCoords(rho, phi, theta);
        expect(cameraPosition(rho, theta, phi)).toBeCloseToArray([v.z, v.x, v.y], tolFor(rho));
      }),
    );
  });

  it('lies at distance ρ from O and at polar angle φ (properties)', () => {
    fc.assert(
      fc.property(rhoArb, thetaArb, phiArb, (rho, theta, phi) => {
        const c = cameraPosition(rho, theta, phi);
        expect([length(c), Math.acos(c[2] / length(c))]).toBeCloseToArray([rho, phi], {
          abs: tolFor(rho),
          rel: 1e-7, // acos is ill-conditioned near 0 and π
        });
      }),
    );
  });

  it('gives the slide values on the axes (φ = π/2, θ = 0 is on i; φ = 0 is on k)', () => {
    expect(cameraPosition(2, 0, PI / 2)).toBeCloseToArray([2, 0, 0], 1e-15);
    expect(cameraPosition(2, PI / 2, PI / 2)).toBeCloseToArray([0, 2, 0], 1e-15);
    expect(cameraPosition(3, 1.234, 0)).toEqual([0, 0, 3]);
  });
});

describe('cameraFactors', () => {
  it('multiplies to the closed form: product(Mu, Ru, Rz, T) = C, to machine precision', () => {
    fc.assert(
      fc.property(rhoArb, thetaArb, phiArb, (rho, theta, phi) => {
        const { T, Rz, Ru, Mu } = cameraFactors(rho, theta, phi);
        expect(product(Mu, Ru, Rz, T)).toBeCloseToArray(cameraMatrix(rho, theta, phi), tolFor(rho));
      }),
      { numRuns: 500 },
    );
  });

  it('is each the inverse of the motion the slide prints first (checked with gl-matrix mat4.invert)', () => {
    fc.assert(
      fc.property(rhoArb, thetaArb, phiArb, (rho, theta, phi) => {
        const inv = cameraFactors(rho, theta, phi);
        const move = cameraPlacementFactors(rho, theta, phi);
        for (const key of ['T', 'Rz', 'Ru', 'Mu'] as const) {
          const reference = glMat4.invert(new Float64Array(16), move[key])!;
          expect(inv[key]).toBeCloseToArray(reference, tolFor(rho));
        }
      }),
    );
  });

  it('prints the entries of the slides ("Transformation inverse" forms)', () => {
    const rho = 5, theta = 0.7, phi = 1.1;
    const [x0, y0, z0] = [rho * Math.sin(phi) * Math.cos(theta), rho * Math.sin(phi) * Math.sin(theta), rho * Math.cos(phi)];
    const { T, Rz, Ru, Mu } = cameraFactors(rho, theta, phi);
    expect(T).toBeCloseToArray(fromRows([[1, 0, 0, -x0], [0, 1, 0, -y0], [0, 0, 1, -z0], [0, 0, 0, 1]]), 1e-15);
    // Rz inverse is the rotation by −(θ − π/2) = π/2 − θ about k: three.js makeRotationZ as reference.
    expect(Rz).toBeCloseToArray(fromThree(new Matrix4().makeRotationZ(PI / 2 - theta)), 1e-15);
    // Ru inverse is the rotation by −(π − φ) = φ − π about U (the camera's x): makeRotationX.
    expect(Ru).toBeCloseToArray(fromThree(new Matrix4().makeRotationX(phi - PI)), 1e-15);
    expect(Mu).toBeCloseToArray(fromThree(new Matrix4().makeScale(-1, 1, 1)), 0);
  });

  it('walks the slide story one factor at a time: T brings C to O, then Rz, Ru, Mu keep it there', () => {
    const rho = 4, theta = 0.3, phi = 0.9;
    const { T, Rz, Ru, Mu } = cameraFactors(rho, theta, phi);
    const C = cameraPosition(rho, theta, phi);
    expect(transformPoint(T, C)).toBeCloseToArray([0, 0, 0], 1e-15);
    // After Rz·T the camera's Oy is parallel to the projection of OC on Oxy (slide "Rotation
    // autour de l'axe k"): O, seen from C, is at −Rz·C = (0, −ρ sin φ, −ρ cos φ), re-derived by hand.
    expect(transformPoint(multiply(Rz, T), [0, 0, 0])).toBeCloseToArray(
      [0, -rho * Math.sin(phi), -rho * Math.cos(phi)],
      1e-14,
    );
    // After Ru, O is straight ahead on the camera's z axis at distance ρ.
    expect(transformPoint(product(Ru, Rz, T), [0, 0, 0])).toBeCloseToArray([0, 0, rho], 1e-14);
    expect(transformPoint(product(Mu, Ru, Rz, T), [0, 0, 0])).toBeCloseToArray([0, 0, rho], 1e-14);
  });

  it('stays finite at the poles and for ρ = 0 (nothing NaN)', () => {
    for (const [rho, phi] of [[1, 0], [1, PI], [0, 0.5]] as const) {
      const f = cameraFactors(rho, 0.4, phi);
      for (const m of [f.T, f.Rz, f.Ru, f.Mu]) expect(m.every(Number.isFinite)).toBe(true);
    }
  });
});

describe('cameraMatrix', () => {
  it('is the slide closed form (re-typed from the slide)', () => {
    fc.assert(
      fc.property(rhoArb, thetaArb, phiArb, (rho, theta, phi) => {
        expect(cameraMatrix(rho, theta, phi)).toBeCloseToArray(slideClosedForm(rho, theta, phi), 0);
      }),
    );
  });

  it('has rows U, V, N orthonormal and LEFT-handed (U ∧ V = −N), N = CO/‖CO‖', () => {
    fc.assert(
      fc.property(rhoArb, thetaArb, phiArb, (rho, theta, phi) => {
        const c = cameraMatrix(rho, theta, phi);
        const row = (i: number): Vec3 => [c[i]!, c[4 + i]!, c[8 + i]!];
        const [U, V, N] = [row(0), row(1), row(2)];
        expectOrthonormal(U, V, N);
        expect(cross(U, V)).toBeCloseToArray(scale(N, -1), 4e-16);
        const C = cameraPosition(rho, theta, phi);
        expect(N).toBeCloseToArray(scale(C, -1 / length(C)), 4e-16 * 4);
      }),
    );
  });

  it('maps the camera to the origin and the world origin to (0, 0, ρ), in front along N', () => {
    fc.assert(
      fc.property(rhoArb, thetaArb, phiArb, (rho, theta, phi) => {
        const c = cameraMatrix(rho, theta, phi);
        expect(transformPoint(c, cameraPosition(rho, theta, phi))).toBeCloseToArray([0, 0, 0], tolFor(rho));
        expect(transformPoint(c, [0, 0, 0])).toBeCloseToArray([0, 0, rho], 0);
      }),
    );
  });

  it('relates to three.js: C = S·(camera.matrixWorldInverse) with S = diag(1, 1, −1, 1), up = k', () => {
    // three.js PerspectiveCamera with up = (0,0,1) placed at C looking at O: right-handed, looks
    // along its −z. Its x is our U, its y our V, its z is −N, so only the third row flips.
    const S = fromRows([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, -1, 0], [0, 0, 0, 1]]);
    fc.assert(
      fc.property(rhoArb, thetaArb, phiInsideArb, (rho, theta, phi) => {
        const cam = new PerspectiveCamera();
        cam.up.set(0, 0, 1);
        cam.position.set(...cameraPosition(rho, theta, phi));
        cam.lookAt(0, 0, 0);
        cam.updateMatrixWorld();
        const view = fromThree(cam.matrixWorldInverse);
        // three goes through a quaternion and a matrix inverse: allow a few more ulps
        expect(cameraMatrix(rho, theta, phi)).toBeCloseToArray(multiply(S, view), tolFor(rho, 64));
        expect(openGLView(cameraMatrix(rho, theta, phi))).toBeCloseToArray(view, tolFor(rho, 64));
      }),
    );
  });

  it('relates to three.js Matrix4.lookAt: C = S·(its rotation with eye as position)⁻¹', () => {
    fc.assert(
      fc.property(rhoArb, thetaArb, phiInsideArb, (rho, theta, phi) => {
        const eye = new Vector3(...cameraPosition(rho, theta, phi));
        const world = new Matrix4().lookAt(eye, new Vector3(0, 0, 0), new Vector3(0, 0, 1)).setPosition(eye);
        const view = invert(fromThree(world))!;
        expect(openGLView(cameraMatrix(rho, theta, phi))).toBeCloseToArray(view, tolFor(rho, 16));
      }),
    );
  });

  it('relates to gl-matrix mat4.lookAt the same way: C = S·lookAt(eye, O, k)', () => {
    fc.assert(
      fc.property(rhoArb, thetaArb, phiInsideArb, (rho, theta, phi) => {
        const view = glMat4.lookAt(new Float64Array(16), cameraPosition(rho, theta, phi), [0, 0, 0], [0, 0, 1]);
        expect(openGLView(cameraMatrix(rho, theta, phi))).toBeCloseToArray(view, tolFor(rho, 16));
        // and S is an involution, so the relation reads both ways
        expect(openGLView(view as Float64Array)).toBeCloseToArray(cameraMatrix(rho, theta, phi), tolFor(rho, 16));
      }),
    );
  });
});

describe('cameraFrame', () => {
  it('is the rows of cameraMatrix', () => {
    fc.assert(
      fc.property(rhoArb, thetaArb, phiArb, (rho, theta, phi) => {
        const { U, V, N } = cameraFrame(theta, phi);
        const c = slideClosedForm(rho, theta, phi);
        expect([...U, ...V, ...N]).toBeCloseToArray([c[0]!, c[4]!, c[8]!, c[1]!, c[5]!, c[9]!, c[2]!, c[6]!, c[10]!], 0);
      }),
    );
  });

  it('stays a left-handed orthonormal frame at φ = 0 and φ = π, with U from θ alone', () => {
    for (const phi of [0, PI]) {
      fc.assert(
        fc.property(thetaArb, (theta) => {
          const { U, V, N } = cameraFrame(theta, phi);
          expectOrthonormal(U, V, N);
          expect(cross(U, V)).toBeCloseToArray(scale(N, -1), 4e-16);
          expect(U).toBeCloseToArray([-Math.sin(theta), Math.cos(theta), 0], 0);
          expect(N).toBeCloseToArray([0, 0, -Math.cos(phi)], 2e-16);
        }),
        { numRuns: 50 },
      );
    }
  });
});

describe('lookAtFrame (the slide as written)', () => {
  it('follows the slide: U = N∧k/‖N∧k‖, V = N∧U/‖N∧U‖, checked against three.js Vector3.cross', () => {
    fc.assert(
      fc.property(pointArb, (n) => {
        fc.pre(Math.hypot(n[0], n[1]) > 1e-3);
        const N3 = new Vector3(...n).normalize();
        const U3 = new Vector3().crossVectors(N3, new Vector3(0, 0, 1)).normalize();
        const V3 = new Vector3().crossVectors(N3, U3).normalize();
        const f = lookAtFrame(n)!;
        expect([...f.U, ...f.V, ...f.N]).toBeCloseToArray([...U3.toArray(), ...V3.toArray(), ...N3.toArray()], 1e-15);
      }),
    );
  });

  it('gives a RIGHT-handed frame whose V points down (opposite to the closed form)', () => {
    fc.assert(
      fc.property(thetaArb, phiInsideArb, (theta, phi) => {
        const f = lookAtFrame(cameraFrame(theta, phi).N)!;
        expectOrthonormal(f.U, f.V, f.N);
        expect(cross(f.U, f.V)).toBeCloseToArray(f.N, 1e-15);
        const closed = cameraFrame(theta, phi);
        expect(f.U).toBeCloseToArray(closed.U, 1e-15);
        expect(f.V).toBeCloseToArray(scale(closed.V, -1), 1e-15);
      }),
    );
  });

  it('accepts another up vector', () => {
    const f = lookAtFrame([0, 0, -2], [0, 1, 0])!;
    // N = −k, U = (−k)∧j = i, V = N∧U = (−k)∧i = −j
    expect([...f.U, ...f.V, ...f.N]).toBeCloseToArray([1, 0, 0, 0, -1, 0, 0, 0, -1], 0);
  });

  it('returns null when N is zero or parallel to up (φ = 0, φ = π), and at the 1e-12 threshold', () => {
    expect(lookAtFrame([0, 0, 0])).toBeNull();
    expect(lookAtFrame([0, 0, 1])).toBeNull();
    expect(lookAtFrame([0, 0, -7])).toBeNull();
    expect(lookAtFrame(cameraFrame(0.4, 0).N)).toBeNull();
    expect(lookAtFrame(cameraFrame(0.4, PI).N)).toBeNull(); // sin π ≈ 1.2e-16, under the threshold
    expect(lookAtFrame([1e-13, 0, 1])).toBeNull();
    expect(lookAtFrame([1e-11, 0, 1])).not.toBeNull();
    expect(lookAtFrame([1, 0, 0], [0, 0, 0])).toBeNull();
    expect(lookAtFrame([NaN, 0, 1])).toBeNull();
  });

  it('never returns NaN', () => {
    fc.assert(
      fc.property(pointArb, pointArb, (n, up) => {
        const f = lookAtFrame(n, up);
        if (f !== null) expect([...f.U, ...f.V, ...f.N].every(Number.isFinite)).toBe(true);
      }),
    );
  });
});

describe('lookAtFrameFixed', () => {
  it('equals the closed-form frame (V = U ∧ N points up, left-handed)', () => {
    fc.assert(
      fc.property(thetaArb, phiInsideArb, real(0.01, 100), (theta, phi, len) => {
        const closed = cameraFrame(theta, phi);
        const f = lookAtFrameFixed(scale(closed.N, len))!;
        expect([...f.U, ...f.V, ...f.N]).toBeCloseToArray([...closed.U, ...closed.V, ...closed.N], 4e-16 * 4);
        expect(cross(f.U, f.V)).toBeCloseToArray(scale(f.N, -1), 1e-15);
      }),
    );
  });

  it('is the slide frame with V reversed (three.js cross as reference for U ∧ N)', () => {
    fc.assert(
      fc.property(pointArb, (n) => {
        fc.pre(Math.hypot(n[0], n[1]) > 1e-3);
        const slide = lookAtFrame(n)!;
        const fixed = lookAtFrameFixed(n)!;
        const V3 = new Vector3().crossVectors(new Vector3(...fixed.U), new Vector3(...fixed.N));
        expect(fixed.V).toBeCloseToArray(V3.toArray(), 1e-15);
        expect(fixed.V).toBeCloseToArray(scale(slide.V, -1), 1e-15);
      }),
    );
  });

  it('returns null in the same degenerate cases', () => {
    expect(lookAtFrameFixed([0, 0, 0])).toBeNull();
    expect(lookAtFrameFixed([0, 0, 3])).toBeNull();
    expect(lookAtFrameFixed(cameraFrame(1, PI).N)).toBeNull();
    expect(lookAtFrameFixed([1, 2, 3], [0, 0, 0])).toBeNull();
  });
});

describe('lookAtMatrix', () => {
  it('equals cameraMatrix for eye = cameraPosition(ρ, θ, φ), target = O, 0 < φ < π', () => {
    fc.assert(
      fc.property(rhoArb, thetaArb, phiInsideArb, (rho, theta, phi) => {
        const m = lookAtMatrix(cameraPosition(rho, theta, phi), [0, 0, 0])!;
        expect(m).toBeCloseToArray(cameraMatrix(rho, theta, phi), tolFor(rho));
      }),
      { numRuns: 500 },
    );
  });

  it('equals S·(gl-matrix mat4.lookAt) for any eye and target (S = diag(1,1,−1,1))', () => {
    fc.assert(
      fc.property(pointArb, pointArb, (eye, target) => {
        fc.pre(Math.hypot(target[0] - eye[0], target[1] - eye[1]) > 1e-2);
        const view = glMat4.lookAt(new Float64Array(16), eye, target, [0, 0, 1]) as Float64Array;
        expect(lookAtMatrix(eye, target)).toBeCloseToArray(openGLView(view), 1e-12);
      }),
    );
  });

  it('maps eye to the origin and target to (0, 0, ‖target − eye‖), and U·k = 0', () => {
    fc.assert(
      fc.property(pointArb, pointArb, (eye, target) => {
        fc.pre(Math.hypot(target[0] - eye[0], target[1] - eye[1]) > 1e-2);
        const m = lookAtMatrix(eye, target)!;
        const d = Math.hypot(target[0] - eye[0], target[1] - eye[1], target[2] - eye[2]);
        expect(transformPoint(m, eye)).toBeCloseToArray([0, 0, 0], 1e-12);
        expect(transformPoint(m, target)).toBeCloseToArray([0, 0, d], 1e-12);
        expect([m[8]!]).toBeCloseToArray([0], 0); // U_z: U ⊥ k exactly
      }),
    );
  });

  it('returns null for eye = target, for N ∥ k (φ = 0, φ = π, eye straight above the target)', () => {
    expect(lookAtMatrix([1, 2, 3], [1, 2, 3])).toBeNull();
    expect(lookAtMatrix(cameraPosition(5, 0.3, 0), [0, 0, 0])).toBeNull();
    expect(lookAtMatrix(cameraPosition(5, 0.3, PI), [0, 0, 0])).toBeNull();
    expect(lookAtMatrix([1, 2, 5], [1, 2, 0])).toBeNull();
    expect(lookAtMatrix([1, 2, -5], [1, 2, 0])).toBeNull();
    expect(lookAtMatrix([0, 0, 1], [1, 0, 0], [0, 0, 0])).toBeNull();
  });

  it('never returns NaN', () => {
    fc.assert(
      fc.property(pointArb, pointArb, (eye, target) => {
        const m = lookAtMatrix(eye, target);
        if (m !== null) expect(m.every(Number.isFinite)).toBe(true);
      }),
    );
  });
});

describe('openGLView', () => {
  it('negates exactly the third row and is an involution', () => {
    fc.assert(
      fc.property(fc.array(fc.double({ noNaN: true, noDefaultInfinity: true }), { minLength: 16, maxLength: 16 }), (a) => {
        const m = Float64Array.from(a);
        const S = fromRows([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, -1, 0], [0, 0, 0, 1]]);
        expect(openGLView(m)).toBeCloseToArray(glMat4.multiply(new Float64Array(16), S, m), 0);
        expect(openGLView(openGLView(m))).toBeCloseToArray(m, 0);
        expect(m).toBeCloseToArray(Float64Array.from(a), 0); // input left unchanged
      }),
    );
  });

  it('gives the world matrix of the three.js camera after inversion (what the lesson feeds three)', () => {
    const rho = 6, theta = PI / 6, phi = PI / 3;
    const world = invert(openGLView(cameraMatrix(rho, theta, phi)))!;
    // the camera world matrix carries the origin to the camera position and −z to N
    expect(transformPoint(world, [0, 0, 0])).toBeCloseToArray(cameraPosition(rho, theta, phi), 1e-14);
    const ahead = transformPoint(world, [0, 0, -1])!;
    const C = cameraPosition(rho, theta, phi);
    expect([ahead[0] - C[0], ahead[1] - C[1], ahead[2] - C[2]]).toBeCloseToArray(cameraFrame(theta, phi).N, 1e-14);
  });
});
