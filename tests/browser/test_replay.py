# SPDX-License-Identifier: BSD-3-Clause
"""The 3D replay of report.html in a real browser: Debian's chromium, headless, driven by
chromedriver through Debian's python3-selenium. The pages are written by the mcdpr program
(MCDPR_BINARY) for scenario 1: its plan, the plan simulated in MuJoCo, and the comparison."""

import io
import os
import pathlib
import re
import subprocess
import time

import pytest
from PIL import Image, ImageChops, ImageStat
from selenium import webdriver
from selenium.webdriver.chrome.service import Service
from selenium.webdriver.common.action_chains import ActionChains
from selenium.webdriver.common.by import By
from selenium.webdriver.support.ui import Select, WebDriverWait

MCDPR = os.environ["MCDPR_BINARY"]
SCENARIO = pathlib.Path(os.environ["MCDPR_EXAMPLES_DIR"]) / "mopick_scenario1.yaml"
PAGE_LIMIT = 5 * 1024 * 1024  # bytes: issue's bound for scenario 1's page


def run(*args):
    subprocess.run([MCDPR, *args], check=True, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)


@pytest.fixture(scope="module")
def folders(tmp_path_factory):
    root = tmp_path_factory.mktemp("replay")
    plan = root / "plan"
    run("plan", str(SCENARIO), "-o", str(plan), "-q", "--starts", "1")
    sim = root / "sim"
    run("simulate", str(plan), "-o", str(sim), "-q")
    return {"plan": plan, "sim": sim, "root": root}


@pytest.fixture(scope="module")
def browser():
    options = webdriver.ChromeOptions()
    options.binary_location = "/usr/bin/chromium"
    for flag in ("--headless=new", "--no-sandbox", "--disable-dev-shm-usage",
                 "--use-angle=swiftshader", "--enable-unsafe-swiftshader",
                 "--window-size=1280,1400", "--force-device-scale-factor=1"):
        options.add_argument(flag)
    options.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    driver = webdriver.Chrome(service=Service("/usr/bin/chromedriver"), options=options)
    driver.set_page_load_timeout(60)
    yield driver
    driver.quit()


def open_page(driver, page):
    driver.get(page.resolve().as_uri())
    WebDriverWait(driver, 30).until(
        lambda d: d.execute_script("return !!(window.mcdprReplay && window.mcdprReplay.ready)"))
    return driver.find_element(By.CSS_SELECTOR, "#mcdpr-replay canvas")


def errors(driver):
    return [e for e in driver.get_log("browser") if e["level"] == "SEVERE"]


def canvas_image(canvas):
    return Image.open(io.BytesIO(canvas.screenshot_as_png)).convert("RGB")


def drag_slider_to(driver, fraction):
    """Clicks the time slider at `fraction` of its width, as a user does."""
    slider = driver.find_element(By.ID, "replay-time")
    width = slider.size["width"]
    ActionChains(driver).move_to_element_with_offset(
        slider, int((fraction - 0.5) * (width - 16)), 0).click().perform()
    return driver.execute_script("return window.mcdprReplay.time()")


def test_the_plan_page_loads_from_a_file_address_with_no_console_error(browser, folders):
    browser.get_log("browser")  # drop what earlier pages logged
    open_page(browser, folders["plan"] / "report.html")
    assert errors(browser) == []
    assert browser.execute_script("return window.mcdprReplay.tracks") == 1
    assert browser.execute_script("return window.mcdprReplay.duration") == pytest.approx(34.5)


def test_the_canvas_is_drawn(browser, folders):
    canvas = open_page(browser, folders["plan"] / "report.html")
    image = canvas_image(canvas)
    assert image.width >= 320 and image.height >= 180
    # A blank canvas is one colour; the scene has the floor, furniture, robot and traces.
    colours = image.getcolors(maxcolors=1 << 20)
    assert len(colours) > 200
    assert max(ImageStat.Stat(image).stddev) > 10


def test_moving_the_slider_moves_the_robot(browser, folders):
    canvas = open_page(browser, folders["plan"] / "report.html")
    t_early = drag_slider_to(browser, 0.1)
    early = canvas_image(canvas)
    at_early = browser.execute_script("return window.mcdprReplay.basePixels(0)")
    t_late = drag_slider_to(browser, 0.7)
    late = canvas_image(canvas)
    at_late = browser.execute_script("return window.mcdprReplay.basePixels(0)")
    assert t_late - t_early > 15  # s: the clicks moved the slider
    clock = browser.find_element(By.ID, "replay-clock").text
    assert clock.startswith("t = %.2f s" % t_late)
    moved = 0
    for (x0, y0), (x1, y1) in zip(at_early, at_late):
        if abs(x1 - x0) + abs(y1 - y0) < 12:
            continue  # this base stands still between the two times
        moved += 1
        # Where the base was drawn, the picture changed.
        box = (int(x0) - 12, int(y0) - 12, int(x0) + 12, int(y0) + 12)
        difference = ImageChops.difference(early.crop(box), late.crop(box))
        assert max(ImageStat.Stat(difference).mean) > 8, (x0, y0)
    assert moved >= 2


def test_the_page_works_with_no_network(browser, folders):
    page = folders["plan"] / "report.html"
    # Outside the inlined scripts, no element names a remote address.
    markup = re.sub(r"<script[^>]*>.*?</script>", "", page.read_text(), flags=re.S)
    assert re.search(r"(?:src|href)\s*=\s*[\"']?(?:[a-z]+:)?//", markup) is None
    browser.set_network_conditions(offline=True, latency=0, download_throughput=0,
                                   upload_throughput=0)
    try:
        browser.get_log("browser")
        canvas = open_page(browser, page)
        assert errors(browser) == []
        fetched = browser.execute_script(
            "return performance.getEntriesByType('resource').map(e => e.name)")
        assert [f for f in fetched if not f.startswith(("file:", "data:"))] == []
        assert len(canvas_image(canvas).getcolors(maxcolors=1 << 20)) > 200
    finally:
        browser.delete_network_conditions()


def test_scenario_one_page_stays_within_five_megabytes(folders):
    assert (folders["plan"] / "report.html").stat().st_size <= PAGE_LIMIT


def test_the_simulation_page_shows_the_planned_and_the_simulated_robot(browser, folders):
    browser.get_log("browser")
    open_page(browser, folders["sim"] / "report.html")
    assert errors(browser) == []
    names = [e.text for e in browser.find_elements(By.CSS_SELECTOR, "#replay-readout td:nth-child(2)")]
    assert names == ["simulated", "planned"]
    drag_slider_to(browser, 0.5)
    mu = [e.text for e in browser.find_elements(By.CSS_SELECTOR, "#replay-readout td:nth-child(4)")]
    assert all(float(m) > 0 for m in mu), mu  # mu of both robots at mid-motion


def test_the_comparison_page_shows_every_planner(browser, folders):
    out = folders["root"] / "compare"
    run("compare", str(SCENARIO), "-o", str(out), "-q", "--starts", "1")
    browser.get_log("browser")
    open_page(browser, out / "report.html")
    assert errors(browser) == []
    names = [e.text for e in browser.find_elements(By.CSS_SELECTOR, "#replay-readout td:nth-child(2)")]
    assert sorted(names) == ["drive", "greedy", "paper"]


def test_play_runs_the_clock_at_the_chosen_speed_and_pause_stops_it(browser, folders):
    open_page(browser, folders["plan"] / "report.html")
    Select(browser.find_element(By.ID, "replay-speed")).select_by_value("4")
    play = browser.find_element(By.ID, "replay-play")
    start = browser.execute_script("return window.mcdprReplay.time()")
    play.click()
    assert play.text == "Pause"
    time.sleep(1.0)
    play.click()
    assert play.text == "Play"
    stopped = browser.execute_script("return window.mcdprReplay.time()")
    # About 4 s of motion in 1 s of wall time (frames are capped at 0.1 s each: a slow software
    # renderer may fall behind, never ahead).
    assert 1.0 < stopped - start <= 4.0 * 1.5
    time.sleep(0.3)
    assert browser.execute_script("return window.mcdprReplay.time()") == stopped
