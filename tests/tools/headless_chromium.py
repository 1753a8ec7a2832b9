#!/usr/bin/env python3
"""Opens a page in headless Chromium over the DevTools protocol (a pipe, no
port), waits until the taut viewer says it is ready, and reports what it saw.

  headless_chromium.py URL [--width W] [--height H] [--screenshot OUT.png]
                       [--eval EXPR] [--timeout SEC] [--chromium PATH]

Prints one JSON object: {"ready", "error", "load_ms" (the page's own
performance.now() when its first frame was drawn, i.e. from navigation start),
"wall_ms" (navigate to ready, seen from here), "requests" (every URL the page
asked for)}. Chromium runs with a fresh profile, no sandbox (root in CI), no
GPU, and host resolution that fails, so a page that needed the network would
show it. Exit 0 when the page got ready, 1 otherwise, 2 if Chromium failed.
"""
import argparse
import base64
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time


class Browser:
    def __init__(self, chromium, profile):
        to_chrome_r, self.to_chrome = os.pipe()
        self.from_chrome, from_chrome_w = os.pipe()

        def child_fds():  # Chromium reads commands on fd 3 and answers on fd 4
            a, b = os.dup(to_chrome_r), os.dup(from_chrome_w)
            os.dup2(a, 3)
            os.dup2(b, 4)

        args = [chromium, '--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
                '--disable-background-networking', '--disable-component-update', '--disable-sync',
                '--disable-extensions', '--host-resolver-rules=MAP * ~NOTFOUND', '--user-data-dir=' + profile,
                '--remote-debugging-pipe', 'about:blank']
        self.proc = subprocess.Popen(args, preexec_fn=child_fds, close_fds=False,
                                     stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        os.close(to_chrome_r)
        os.close(from_chrome_w)
        self.buffer = b''
        self.next_id = 0
        self.events = []

    def _receive(self, deadline):
        while b'\0' not in self.buffer:
            if time.time() > deadline:
                raise TimeoutError('no answer from Chromium')
            chunk = os.read(self.from_chrome, 1 << 20)
            if not chunk:
                raise RuntimeError('Chromium closed the pipe')
            self.buffer += chunk
        message, self.buffer = self.buffer.split(b'\0', 1)
        return json.loads(message)

    def call(self, method, params=None, session=None, timeout=60):
        self.next_id += 1
        message = {'id': self.next_id, 'method': method, 'params': params or {}}
        if session:
            message['sessionId'] = session
        os.write(self.to_chrome, json.dumps(message).encode() + b'\0')
        deadline = time.time() + timeout
        while True:
            answer = self._receive(deadline)
            if answer.get('id') == self.next_id:
                if 'error' in answer:
                    raise RuntimeError(method + ': ' + json.dumps(answer['error']))
                return answer['result']
            self.events.append(answer)

    def close(self):
        try:
            self.call('Browser.close', timeout=10)
        except Exception:
            pass
        try:
            self.proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            self.proc.wait()


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('url')
    ap.add_argument('--width', type=int, default=800)
    ap.add_argument('--height', type=int, default=600)
    ap.add_argument('--screenshot')
    ap.add_argument('--eval', help='a JavaScript expression to evaluate once ready; its value is "eval"')
    ap.add_argument('--timeout', type=float, default=120)
    ap.add_argument('--chromium', default=shutil.which('chromium') or 'chromium')
    a = ap.parse_args()
    profile = tempfile.mkdtemp(prefix='taut_chromium_')
    browser = None
    try:
        browser = Browser(a.chromium, profile)
        target = browser.call('Target.createTarget', {'url': 'about:blank'}, timeout=a.timeout)['targetId']
        session = browser.call('Target.attachToTarget', {'targetId': target, 'flatten': True})['sessionId']
        browser.call('Emulation.setDeviceMetricsOverride',
                     {'width': a.width, 'height': a.height, 'deviceScaleFactor': 1, 'mobile': False}, session)
        browser.call('Network.enable', {}, session)
        browser.call('Page.enable', {}, session)
        start = time.time()
        browser.call('Page.navigate', {'url': a.url}, session)
        wait = ('new Promise(done => { const poll = () => { const v = window.tautViewer;'
                ' if (v && (v.ready || v.error)) done({ready: v.ready, error: v.error, load_ms: v.loadMs});'
                ' else setTimeout(poll, 5); }; poll(); })')
        state = browser.call('Runtime.evaluate', {'expression': wait, 'awaitPromise': True, 'returnByValue': True},
                             session, timeout=a.timeout)['result']['value']
        state['wall_ms'] = (time.time() - start) * 1000.0
        if a.eval:
            state['eval'] = browser.call('Runtime.evaluate', {'expression': a.eval, 'returnByValue': True},
                                         session)['result'].get('value')
        if a.screenshot:
            shot = browser.call('Page.captureScreenshot', {'format': 'png'}, session, timeout=a.timeout)
            with open(a.screenshot, 'wb') as f:
                f.write(base64.b64decode(shot['data']))
        state['requests'] = [e['params']['request']['url'] for e in browser.events
                             if e.get('method') == 'Network.requestWillBeSent']
        print(json.dumps(state))
        return 0 if state.get('ready') else 1
    except Exception as e:  # Chromium missing, crashed or timed out
        print(json.dumps({'ready': False, 'error': 'chromium: ' + str(e)}))
        return 2
    finally:
        if browser:
            browser.close()
        shutil.rmtree(profile, ignore_errors=True)


if __name__ == '__main__':
    sys.exit(main())
