#!/usr/bin/env python3
"""Times raja preview: from a save of the scene file to its final image on the event stream.

Usage: scripts/preview-timing.py [SCENE] [SAVES] [-- PREVIEW OPTIONS...]
(default: scenes/nested-glass.raj, 3 saves). Copies SCENE to a temporary directory, runs
`./raja preview COPY` there, reads the page's event stream as a browser would, and prints
the time from the start of the process to the first final image (a cold JVM: start-up,
reading and the first render), then for each save (a new file renamed over the copy, as
editors save; each save changes a colour, so every render is new) the time from the save to
its final image, and the passes' times that the server reports. Stops the preview at the end.
"""
import json, os, re, shutil, signal, subprocess, sys, tempfile, threading, time, urllib.request

here = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
args = sys.argv[1:]
extra = []
if '--' in args:
    extra = args[args.index('--') + 1:]
    args = args[:args.index('--')]
scene = os.path.abspath(args[0]) if args else os.path.join(here, 'scenes', 'nested-glass.raj')
saves = int(args[1]) if len(args) > 1 else 3

work = tempfile.mkdtemp(prefix='raja-preview-timing-')
copy = os.path.join(work, os.path.basename(scene))
shutil.copy(scene, copy)
text = open(copy).read()
colour = re.search(r'RGB \{ ([0-9.]+) ; ([0-9.]+) ; ([0-9.]+) \}', text)

t_start = time.monotonic()
proc = subprocess.Popen([os.path.join(here, 'raja'), 'preview', os.path.basename(copy)] + extra, cwd=work,
                        stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, start_new_session=True)
finals = []            # (monotonic time, frame data) of each final pass
cond = threading.Condition()
try:
    url = None
    for line in proc.stdout:
        m = re.search(r'(http://127\.0\.0\.1:\d+/[0-9a-f]+/)', line)
        if m:
            url = m.group(1)
            break
        sys.stderr.write(line)
    if url is None:
        sys.exit('no URL printed')

    def read_events():
        with urllib.request.urlopen(url + 'events') as r:
            event = None
            for raw in r:
                line = raw.decode('utf-8').rstrip('\n')
                if line.startswith('event: '):
                    event = line[7:]
                elif line.startswith('data: ') and event == 'frame':
                    d = json.loads(line[6:])
                    if d['final']:
                        d.pop('image')
                        with cond:
                            finals.append((time.monotonic(), d))
                            cond.notify_all()

    threading.Thread(target=read_events, daemon=True).start()

    def wait_final(n, limit=300):
        end = time.monotonic() + limit
        with cond:
            while len(finals) < n:
                if not cond.wait(max(0.1, end - time.monotonic())) and time.monotonic() > end:
                    sys.exit('no final image came')
            return finals[n - 1]

    t, d = wait_final(1)
    print('first render (cold JVM): %.2f s from the start of the process to the final image; '
          'the server: %.2f s from before the scene was read' % (t - t_start, d['sinceChangeMs'] / 1000))
    for k in range(1, saves + 1):
        time.sleep(1.0)
        v = '%.3f' % (0.05 + 0.1 * k)
        new = text.replace(colour.group(0), 'RGB { %s ; %s ; %s }' % (v, colour.group(2), colour.group(3)), 1)
        tmp = os.path.join(work, '.' + os.path.basename(copy) + '.tmp')
        with open(tmp, 'w') as f:
            f.write(new)
        t0 = time.monotonic()
        os.replace(tmp, copy)
        t, d = wait_final(k + 1)
        print('save %d (warm JVM): %.2f s from the save to the final image; the server: %.2f s from the change '
              'seen, final pass %s %.2f s, %d rays in all passes' % (k, t - t0, d['sinceChangeMs'] / 1000, d['name'],
                                                                    d['passMs'] / 1000, d['rays']))
finally:
    os.killpg(proc.pid, signal.SIGTERM)
    proc.wait(10)
    shutil.rmtree(work, ignore_errors=True)
