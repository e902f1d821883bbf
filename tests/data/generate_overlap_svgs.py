#!/usr/bin/env python3
# Writes overlapping_blobs.svg and star_3000.svg (issue 26 fill tests) into the current folder.
# Generates tests/data/overlapping_blobs.svg: 64 filled paths of cubic curves, all overlapping
# around the centre, some self-crossing (star loops), some even-odd, some translucent.
import math, random
random.seed(26)
W = 400
out = ['<svg xmlns="http://www.w3.org/2000/svg" width="400" height="400" viewBox="0 0 400 400">',
       '<!-- Generated for issue 26: dozens of overlapping, self-crossing filled curve paths. -->']
for i in range(64):
    cx = 200 + random.uniform(-90, 90)
    cy = 200 + random.uniform(-90, 90)
    r = random.uniform(40, 110)
    k = random.choice([5, 7, 9, 11, 13])
    step = random.choice([1, 2, 3]) if k > 5 else random.choice([1, 2])
    rot = random.uniform(0, 2 * math.pi)
    pts = []
    for j in range(k):
        a = rot + 2 * math.pi * ((j * step) % k) / k
        rr = r * random.uniform(0.6, 1.0)
        pts.append((cx + rr * math.cos(a), cy + rr * math.sin(a)))
    d = 'M%.2f %.2f' % pts[0]
    for j in range(k):
        p = pts[j]; q = pts[(j + 1) % k]
        # control points bulge sideways: curves that cross their neighbours
        dx, dy = q[0] - p[0], q[1] - p[1]
        b1 = random.uniform(-0.5, 0.5); b2 = random.uniform(-0.5, 0.5)
        c1 = (p[0] + dx / 3 - dy * b1, p[1] + dy / 3 + dx * b1)
        c2 = (p[0] + 2 * dx / 3 - dy * b2, p[1] + 2 * dy / 3 + dx * b2)
        d += ' C%.2f %.2f %.2f %.2f %.2f %.2f' % (c1 + c2 + q)
    d += 'Z'
    rule = ' fill-rule="evenodd"' if i % 4 == 3 else ''
    col = '#%02x%02x%02x' % (random.randrange(256), random.randrange(256), random.randrange(256))
    out.append('<path d="%s" fill="%s"%s/>' % (d, col, rule))
out.append('</svg>')
open('overlapping_blobs.svg', 'w').write('\n'.join(out) + '\n')

# A single 3,000-segment self-crossing path: the star polygon {3000/11} (each chord crosses about
# 20 others: ~30k crossings) with a wobbling radius, so the crossings are not concurrent.
pts = []
n, step = 3000, 11
for j in range(n):
    a = 2 * math.pi * ((j * step) % n) / n
    rad = 180 * (1 + 0.08 * math.sin(7 * a))
    pts.append((200 + 0.95 * rad * math.cos(a), 200 + 0.95 * rad * math.sin(a)))
d = 'M' + ' L'.join('%.3f %.3f' % p for p in pts) + 'Z'
open('star_3000.svg', 'w').write('<svg xmlns="http://www.w3.org/2000/svg" width="400" height="400" viewBox="0 0 400 400">\n'
    '<!-- Generated for issue 26: one self-crossing path of 3,000 straight segments (a wobbly star polygon {3000/11}). -->\n'
    '<path d="%s" fill="black" fill-rule="evenodd"/>\n</svg>\n' % d)
