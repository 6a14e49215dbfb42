# tests of tools/browser: a real chromium-headless-shell, each test its own browser.
shadebook_test(browser_test SOURCES browser_test.cpp LIBS shadebook::browser LABELS browser)
