shizuku_test(test_io
  SOURCES VtpRoundTripTest.cpp VtpReaderErrorsTest.cpp VtpBinaryHeaderTest.cpp PvdSeriesTest.cpp CsvWriterTest.cpp CasePathsTest.cpp CsvSeriesTest.cpp
  LIBS Shizuku::io VTK::IOXML VTK::CommonDataModel)
