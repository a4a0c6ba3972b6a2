<?xml version="1.0" encoding="UTF-8"?>
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-symskel-session">
    <sub-class-of type="application/json"/>
    <comment>SymSkel Studio session</comment>
    <comment xml:lang="zh_CN">SymSkel 工作室会话</comment>
    <glob pattern="*.symskel"/>
  </mime-type>
</mime-info>
