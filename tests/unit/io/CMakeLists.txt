shizuku_test(test_io
  SOURCES VtpRoundTripTest.cpp VtpReaderErrorsTest.cpp PvdSeriesTest.cpp CsvWriterTest.cpp CsvSeriesTest.cpp
  LIBS Shizuku::io)
