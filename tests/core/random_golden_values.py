#!/usr/bin/env python3
"""Independent reference for the golden values of tests/core/random_test.cc.

A plain-Python port of the documented algorithms of framework/core/random.h (xoshiro256** with
SplitMix64 seeding, Uniform01, UniformInt by rejection, Box-Muller, Robert 1995's truncated
normal, Exponential, Categorical, Fisher-Yates from the back). Python's math functions are the C
library's, so the printed values (%.17g) agree bit for bit with rpd's. Run: python3 THIS_FILE
"""
import math
M=(1<<64)-1
def mix(z):
    z=((z^(z>>30))*0xbf58476d1ce4e5b9)&M
    z=((z^(z>>27))*0x94d049bb133111eb)&M
    return z^(z>>31)
def rotl(x,k): return ((x<<k)|(x>>(64-k)))&M
class G:
    def __init__(s,seed):
        st=seed; s.s=[]
        for i in range(4):
            st=(st+0x9e3779b97f4a7c15)&M; s.s.append(mix(st))
    def __call__(s):
        a=s.s; r=(rotl((a[1]*5)&M,7)*9)&M; t=(a[1]<<17)&M
        a[2]^=a[0]; a[3]^=a[1]; a[1]^=a[2]; a[0]^=a[3]; a[2]^=t; a[3]=rotl(a[3],45); return r
def u01(g): return (g()>>11)*2.0**-53
def uni(g,lo,hi): return lo+(hi-lo)*u01(g)
def uint(g,lo,hi):
    n=hi-lo+1; limit=M-((M%n+1)%n)
    while True:
        x=g()
        if x<=limit: return lo+x%n
def normal(g,m,s):
    u1=1.0-u01(g); u2=u01(g)
    return m+s*(math.sqrt(-2.0*math.log(u1))*math.cos(2.0*math.pi*u2))
def expo(g,r): return -math.log(1.0-u01(g))/r
def tail(g,a,b):
    if b-a<0.5:
        while True:
            z=uni(g,a,b)
            if u01(g)<=math.exp((a*a-z*z)/2.0): return z
    al=(a+math.sqrt(a*a+4.0))/2.0
    while True:
        z=a+expo(g,al)
        if z>b: continue
        d=z-al
        if u01(g)<=math.exp(-d*d/2.0): return z
def tstd(g,a,b):
    if a>=0: return tail(g,a,b)
    if b<=0: return -tail(g,-b,-a)
    if b-a<math.sqrt(2*math.pi):
        while True:
            z=uni(g,a,b)
            if u01(g)<=math.exp(-z*z/2.0): return z
    while True:
        z=normal(g,0,1)
        if a<=z<=b: return z
def tn(g,m,s,lo,hi):
    x=m+s*tstd(g,(lo-m)/s,(hi-m)/s); return min(max(x,lo),hi)
def cat(g,w):
    t=u01(g)*sum(w); c=0; last=0
    for i,x in enumerate(w):
        if x<=0: continue
        last=i; c+=x
        if t<c: return i
    return last
def shuffle(g,v):
    for i in range(len(v),1,-1):
        j=uint(g,0,i-1); v[i-1],v[j]=v[j],v[i-1]
    return v
f=lambda x:'%.17g'%x
g=G(7); print('normal', [f(normal(g,0,1)) for _ in range(4)])
g=G(7); print('normal23', [f(normal(g,2,3)) for _ in range(2)])
g=G(11); print('tn wide', [f(tn(g,0,1,-3,3)) for _ in range(3)])
g=G(11); print('tn narrow', [f(tn(g,0,1,-0.5,0.5)) for _ in range(3)])
g=G(11); print('tn tail', [f(tn(g,0,1,2.0,math.inf)) for _ in range(3)])
g=G(11); print('tn lefttail', [f(tn(g,1,2,-9,-3)) for _ in range(3)])
g=G(11); print('tn narrowtail', [f(tn(g,1,2,9.0,9.5)) for _ in range(3)])
g=G(13); print('bern', [u01(g)<0.3 for _ in range(10)])
g=G(17); print('cat', [cat(g,[1.0,0.0,3.0,0.5]) for _ in range(10)])
g=G(19); print('uint', [uint(g,-3,3) for _ in range(10)])
g=G(19); print('uint big', [uint(g,0,(1<<62)+12345) for _ in range(3)])
g=G(23); print('shuffle', shuffle(g,list(range(10))))
g=G(29); print('Dunif', [f(uni(g,0.2,0.8)) for _ in range(3)])
g=G(29); print('Dgauss', [f(normal(g,0.5,0.1)) for _ in range(3)])
g=G(29); print('Dtg', [f(tn(g,0.5,0.1,0.4,0.9)) for _ in range(3)])
g=G(31); print('expo', [f(expo(g,4.0)) for _ in range(3)])
