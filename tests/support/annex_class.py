# The annex's Quaternion class ("Quaternions : Classe", A. Nédélec's slides, after wikibooks
# "Mathématiques avec Python et Ruby"), as the slides print it, plus what the slides leave out:
# the accessors get_a/set_a/get_b/set_b/get_point and __repr__ in the form of the slide's output,
# and __truediv__ = __div__ (Python 3 calls __truediv__ for /; __div__ alone works only in Python 2).
# Run `python3 tests/support/annex_class.py`: the reference values of
# tests/unit/lessons/quaternion-algebra-class.test.ts come from its output (Python 3.11.7).
from math import hypot, pi, sin, cos, sqrt
class Quaternion:
    def __init__(self, a, b):
        self.a = a
        self.b = b
    def __neg__(self):
        return Quaternion(-self.a, -self.b)
    def __add__(self, other):
        return Quaternion(self.a + other.a, self.b + other.b)
    def __sub__(self, other):
        return Quaternion(self.a - other.a, self.b - other.b)
    def __mul__(self, other):
        c = self.a * other.a - self.b * other.b.conjugate()
        d = self.a * other.b + self.b * other.a.conjugate()
        return Quaternion(c, d)
    def __rmul__(self, k):
        return Quaternion(self.a * k, self.b * k)
    def __abs__(self):
        return hypot(abs(self.a), abs(self.b))
    def conjugate(self):
        return Quaternion(self.a.conjugate(), -self.b)
    def inverse(self):
        q = self.conjugate()
        q.set_a(q.get_a() / abs(self)**2)
        q.set_b(q.get_b() / abs(self)**2)
        return q
    def __div__(self, other):
        return self * (1. / abs(other)**2 * other.conjugate())
    __truediv__ = __div__
    def __pow__(self, n):
        r = 1
        for i in range(n):
            r = r * self
        return r
    def get_a(self): return self.a
    def set_a(self, a): self.a = a
    def get_b(self): return self.b
    def set_b(self, b): self.b = b
    def get_point(self): return (self.a.imag, self.b.real, self.b.imag)
    def __repr__(self):
        return '(' + str(self.a.real) + ')+(' + str(self.a.imag) + ')i+(' + str(self.b.real) + ')j+(' + str(self.b.imag) + ')k'

def session(pv, qv):
    """What tests/unit/lessons/quaternion-algebra-class.test.ts compares classLines with."""
    p = Quaternion(complex(pv[0], pv[1]), complex(pv[2], pv[3]))
    q = Quaternion(complex(qv[0], qv[1]), complex(qv[2], qv[3]))
    for expr in ['abs(q)', 'q.inverse()', 'p/q', '(p/q)*q', 'q**2', 'q**3', 'q**0']:
        print('>>> ' + expr)
        try:
            print(repr(eval(expr)))
        except ZeroDivisionError as e:
            print('ZeroDivisionError: ' + str(e))

if __name__ == "__main__":
    # the annex's own test ("Quaternions : Tests")
    p0, p1, p2, p3 = 0, 1, 1, 1
    p = Quaternion(complex(p0, p1), complex(p2, p3))
    theta = pi
    q0 = cos(theta / 2.)
    q1, q2, q3 = 0.0, -sqrt(2) / 2, sqrt(2) / 2
    q1 = sin(theta / 2.) * q1; q2 = sin(theta / 2.) * q2; q3 = sin(theta / 2.) * q3
    q = Quaternion(complex(q0, q1), complex(q2, q3))
    qp = q * p
    print("Q*P:" + repr(qp))
    result = qp * q.inverse()
    print("Q*P*Q^1:" + repr(result))
    print("result:" + repr(result.get_point()))
    # the rest of the class on the test's own P and Q
    print("abs(P):", repr(abs(p)))
    print("abs(Q):", repr(abs(q)))
    print("Q.inverse():", q.inverse())
    print("(Q*P)/Q:", qp / q)
    print("Q**2:", q ** 2)
    print("Q**-1:", repr(q ** -1))
    # the page's session for the lesson's default p, q, for q = 0, and for the "annex" example button
    session([1, 0.5, 0.5, 1.5], [0.5, -0.5, 1, 0.5])
    session([1, 0.5, 0.5, 1.5], [0, 0, 0, 0])
    session([0, 1, 1, 1], [0, 0, -0.71, 0.71])
