<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="zh_CN">
<context>
    <name>BenchCheck</name>
    <message>
        <source>Turntable</source>
        <translation>转台</translation>
    </message>
    <message>
        <source>faulted: %1</source>
        <translation>故障：%1</translation>
    </message>
    <message>
        <source>at rotation %1°, tilt %2°</source>
        <translation>位于旋转 %1°，俯仰 %2°</translation>
    </message>
    <message>
        <source>Star simulator</source>
        <translation>星模拟器</translation>
    </message>
    <message>
        <source>the lamp did not light</source>
        <translation>光源未点亮</translation>
    </message>
    <message>
        <source>single star on, magnitude %1</source>
        <translation>单星已开启，星等 %1</translation>
    </message>
    <message>
        <source>Star sensor</source>
        <translation>星敏感器</translation>
    </message>
    <message>
        <source>the frame has %1 pixels, the detector %2</source>
        <translation>图像有 %1 个像素，探测器为 %2 个</translation>
    </message>
    <message>
        <source>frame %1 captured, %2 x %3 px, peak %4 ADU, sensor %5 °C</source>
        <translation>已采集第 %1 帧，%2 x %3 px，峰值 %4 ADU，敏感器 %5 °C</translation>
    </message>
    <message>
        <source>Environment monitor</source>
        <translation>环境监测仪</translation>
    </message>
    <message>
        <source>%1 °C, %2 %RH, %3 hPa</source>
        <translation>%1 °C，%2 %RH，%3 hPa</translation>
    </message>
    <message>
        <source>the attitude from its stream is not valid (%1 stars used)</source>
        <translation>其数据流中的姿态无效(使用 %1 颗星)</translation>
    </message>
    <message>
        <source>attitude received, %1 stars used, q = (%2, %3, %4, %5), sensor %6 °C</source>
        <translation>已收到姿态,使用 %1 颗星,q = (%2, %3, %4, %5),敏感器 %6 °C</translation>
    </message>
    <message>
        <source>Sensor link</source>
        <translation>敏感器链路</translation>
    </message>
    <message>
        <source>the link is down: %1</source>
        <translation>链路已断开:%1</translation>
    </message>
    <message>
        <source>bad frames are %1 % of the link&apos;s frames (%2 of %3), above the limit of %4 %</source>
        <translation>坏帧占链路帧数的 %1 %(%3 帧中 %2 帧),超过限值 %4 %</translation>
    </message>
    <message>
        <source>dropped frames are %1 % of the link&apos;s frames (%2 of %3), above the limit of %4 %</source>
        <translation>丢帧占链路帧数的 %1 %(%3 帧中 %2 帧),超过限值 %4 %</translation>
    </message>
    <message>
        <source>%1: %2 good frames, bad %3 %, dropped %4 % (limit %5 %), %6 Hz</source>
        <translation>%1:%2 个好帧,坏帧 %3 %,丢帧 %4 %(限值 %5 %),%6 Hz</translation>
    </message>
    <message>
        <source>Star centroids</source>
        <translation>星点质心</translation>
    </message>
    <message>
        <source>reported by the sensor with each output: te-single, HSFE and LSFE use them</source>
        <translation>由敏感器随每次输出报告:te-single、HSFE 和 LSFE 使用它们</translation>
    </message>
    <message>
        <source>none: the sensor sends no pixels and reports no centroids, so only te-static can run</source>
        <translation>无:敏感器不发送像素,也不报告质心,因此只能运行 te-static</translation>
    </message>
</context>
<context>
    <name>BenchDescription</name>
    <message>
        <source>virtual clock</source>
        <translation>虚拟时钟</translation>
    </message>
    <message>
        <source>real-time clock</source>
        <translation>实时时钟</translation>
    </message>
    <message>
        <source>bench %1</source>
        <translation>内置测试台 %1</translation>
    </message>
    <message>
        <source>simulated bench, profile %1 (seed %2, %3)</source>
        <translation>仿真测试台，仿真配置 %1（随机种子 %2，%3）</translation>
    </message>
    <message>
        <source>, configured by %1</source>
        <translation>，由 %1 配置</translation>
    </message>
    <message>
        <source>bench configured by %1: %2; %3</source>
        <translation>由 %1 配置的测试台：%2；%3</translation>
    </message>
    <message>
        <source>sim devices: profile %1, seed %2</source>
        <translation>仿真设备：仿真配置 %1，随机种子 %2</translation>
    </message>
    <message>
        <source>star sensor simulated locally; it does not see the remote table</source>
        <translation>星敏感器为本地仿真，看不到远程转台</translation>
    </message>
    <message>
        <source>simulated bench (seed %1, %2)</source>
        <translation>仿真测试台（随机种子 %1，%2）</translation>
    </message>
</context>
<context>
    <name>IdentityRules</name>
    <message>
        <source>The unit&apos;s serial number is required.</source>
        <translation>被测产品序列号为必填项。</translation>
    </message>
    <message>
        <source>Serial &quot;%1&quot; does not match %2 (1-64 letters, digits and . _ / - #, starting with a letter or a digit).</source>
        <translation>序列号“%1”不符合 %2（1-64 个字母、数字及 . _ / - #，须以字母或数字开头）。</translation>
    </message>
</context>
<context>
    <name>LabGaugeJudge</name>
    <message>
        <source>Temperature</source>
        <translation>温度</translation>
    </message>
    <message>
        <source>Humidity</source>
        <translation>湿度</translation>
    </message>
    <message>
        <source>Pressure</source>
        <translation>气压</translation>
    </message>
    <message>
        <source>unreadable (%1)</source>
        <translation>无法读取（%1）</translation>
    </message>
    <message>
        <source>below the minimum %1 %2</source>
        <translation>低于下限 %1 %2</translation>
    </message>
    <message>
        <source>above the maximum %1 %2</source>
        <translation>高于上限 %1 %2</translation>
    </message>
    <message>
        <source>in range %1–%2 %3</source>
        <translation>在范围 %1–%2 %3 内</translation>
    </message>
    <message>
        <source>no lab limit</source>
        <translation>无实验室限值</translation>
    </message>
    <message>
        <source>waiting for the first reading</source>
        <translation>等待首个读数</translation>
    </message>
    <message>
        <source>read failed: %1</source>
        <translation>读取失败：%1</translation>
    </message>
    <message>
        <source>stale: no answer for %1 s</source>
        <translation>过期：%1 s 无应答</translation>
    </message>
    <message>
        <source>read %1 s ago</source>
        <translation>%1 s 前读取</translation>
    </message>
    <message>
        <source>no reading yet</source>
        <translation>尚无读数</translation>
    </message>
</context>
<context>
    <name>PartProgress</name>
    <message>
        <source>every step failed</source>
        <translation>每一步都失败</translation>
    </message>
    <message>
        <source>every step was skipped</source>
        <translation>每一步都被跳过</translation>
    </message>
    <message>
        <source>the run did not finish</source>
        <translation>测试未完成</translation>
    </message>
    <message>
        <source>not reached: the run stopped before it</source>
        <translation>未执行：测试在此之前已停止</translation>
    </message>
    <message>
        <source>not analysed: %1</source>
        <translation>未分析：%1</translation>
    </message>
    <message>
        <source>waiting</source>
        <translation>等待中</translation>
    </message>
    <message>
        <source>running</source>
        <translation>运行中</translation>
    </message>
    <message>
        <source>done</source>
        <translation>已完成</translation>
    </message>
    <message>
        <source>failed</source>
        <translation>失败</translation>
    </message>
    <message>
        <source>skipped</source>
        <translation>已跳过</translation>
    </message>
    <message>
        <source>%1 / %2 steps</source>
        <translation>%1 / %2 步</translation>
    </message>
    <message numerus="yes">
        <source>, %n failed</source>
        <translation>
            <numerusform>，%n 步失败</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>, %n skipped</source>
        <translation>
            <numerusform>，%n 步跳过</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>PlannerFields</name>
    <message>
        <source>not a whole number: &quot;%1&quot;</source>
        <translation>不是整数：“%1”</translation>
    </message>
    <message>
        <source>too large: %1</source>
        <translation>数值过大：%1</translation>
    </message>
    <message>
        <source>not a number: &quot;%1&quot;</source>
        <translation>不是数字：“%1”</translation>
    </message>
    <message>
        <source>expected true or false, got &quot;%1&quot;</source>
        <translation>应为 true 或 false，实际为“%1”</translation>
    </message>
    <message>
        <source>Seed</source>
        <translation>随机种子</translation>
    </message>
    <message>
        <source>not a non-negative whole number: &quot;%1&quot;</source>
        <translation>不是非负整数：“%1”</translation>
    </message>
    <message>
        <source>Short-travel visit order</source>
        <translation>短行程访问顺序</translation>
    </message>
    <message>
        <source>Duration (s)</source>
        <translation>时长 (s)</translation>
    </message>
    <message>
        <source>Attitude rate (Hz)</source>
        <translation>姿态输出频率 (Hz)</translation>
    </message>
    <message>
        <source>Chunk per step (s)</source>
        <translation>每步时长 (s)</translation>
    </message>
    <message>
        <source>Positions N</source>
        <translation>位置数 N</translation>
    </message>
    <message>
        <source>Captures per position K</source>
        <translation>每个位置采集数 K</translation>
    </message>
    <message>
        <source>Field fraction</source>
        <translation>视场比例</translation>
    </message>
    <message>
        <source>Micro-step (px)</source>
        <translation>微步长 (px)</translation>
    </message>
    <message>
        <source>Steps per route</source>
        <translation>每条路径步数</translation>
    </message>
    <message>
        <source>Captures per step</source>
        <translation>每步采集数</translation>
    </message>
    <message>
        <source>Region fraction</source>
        <translation>区域比例</translation>
    </message>
    <message>
        <source>Points N</source>
        <translation>点数 N</translation>
    </message>
    <message>
        <source>Captures per point M</source>
        <translation>每点采集数 M</translation>
    </message>
    <message>
        <source>Jittered grid</source>
        <translation>抖动网格</translation>
    </message>
    <message>
        <source>Micro-step (″ or °)</source>
        <translation>微步长（″ 或 °）</translation>
    </message>
    <message>
        <source>not an angle: &quot;%1&quot; (arcsec as 10″, degrees as 0.0028°, or pixels as 0.285 px)</source>
        <translation>不是角度：“%1”（角秒写作 10″，度写作 0.0028°，像素写作 0.285 px）</translation>
    </message>
    <message>
        <source>= %1 px</source>
        <translation>= %1 像素</translation>
    </message>
    <message>
        <source>Drift reference every (steps, 0 = none)</source>
        <translation>漂移参考点间隔（步，0 = 不设）</translation>
    </message>
    <message>
        <source>Drift reference every (points, 0 = none)</source>
        <translation>漂移参考点间隔（点，0 = 不设）</translation>
    </message>
    <message>
        <source>Brightest magnitude</source>
        <translation>最亮星等</translation>
    </message>
    <message>
        <source>Faintest magnitude</source>
        <translation>最暗星等</translation>
    </message>
    <message>
        <source>Magnitude step</source>
        <translation>星等步长</translation>
    </message>
    <message>
        <source>Field positions</source>
        <translation>视场位置数</translation>
    </message>
    <message>
        <source>Off-axis radius (fraction of the half-width)</source>
        <translation>离轴半径（半宽的比例）</translation>
    </message>
    <message>
        <source>Captures per magnitude K</source>
        <translation>每个星等的采集次数 K</translation>
    </message>
    <message>
        <source>Samples per rate and axis</source>
        <translation>每个角速度和轴的采样数</translation>
    </message>
    <message>
        <source>Field fraction the sweeps cross</source>
        <translation>扫描经过的视场比例</translation>
    </message>
    <message>
        <source>Setpoints (°C, in order)</source>
        <translation>设定点（°C，按顺序）</translation>
    </message>
    <message>
        <source>Settled below (°C/min)</source>
        <translation>稳定判据：低于（°C/min）</translation>
    </message>
    <message>
        <source>Settled for (s)</source>
        <translation>稳定保持时间（s）</translation>
    </message>
    <message>
        <source>Temperature sampled every (s)</source>
        <translation>温度采样间隔（s）</translation>
    </message>
    <message>
        <source>Settle timeout (s)</source>
        <translation>稳定超时（s）</translation>
    </message>
    <message>
        <source>entry %1 of %2, &quot;%3&quot;, is not %4</source>
        <translation>第 %1 项（共 %2 项）“%3”不是%4</translation>
    </message>
    <message>
        <source>a number</source>
        <translation>数字</translation>
    </message>
    <message>
        <source>Axes</source>
        <translation>轴</translation>
    </message>
    <message>
        <source>azimuth</source>
        <translation>方位轴</translation>
    </message>
    <message>
        <source>tilt</source>
        <translation>俯仰轴</translation>
    </message>
    <message>
        <source>both at once</source>
        <translation>两轴同时</translation>
    </message>
    <message>
        <source>choose at least one axis</source>
        <translation>请至少选择一个轴</translation>
    </message>
    <message>
        <source>Rates (°/s, in order)</source>
        <translation>角速率（°/s，按顺序）</translation>
    </message>
    <message>
        <source>one of %1</source>
        <translation>%1 之一</translation>
    </message>
</context>
<context>
    <name>QObject</name>
    <message>
        <source>%1
unit %2 %3, %4, %5</source>
        <translation>%1
产品 %2 %3，%4，%5</translation>
    </message>
    <message>
        <source>
not analysed: %1</source>
        <translation>
未分析：%1</translation>
    </message>
    <message>
        <source>%1 committed: %2 done, %3 skipped, %4 failed</source>
        <translation>%1 已提交：%2 完成，%3 跳过，%4 失败</translation>
    </message>
    <message>
        <source>CSV data (*.csv)</source>
        <translation>CSV 数据 (*.csv)</translation>
    </message>
    <message>
        <source>SVG drawing (*.svg)</source>
        <translation>SVG 矢量图 (*.svg)</translation>
    </message>
    <message>
        <source>PNG image (*.png)</source>
        <translation>PNG 图像 (*.png)</translation>
    </message>
    <message>
        <source>Export plot</source>
        <translation>导出图表</translation>
    </message>
    <message>
        <source>Could not write %1: %2</source>
        <translation>无法写入 %1：%2</translation>
    </message>
    <message>
        <source>Export PNG…</source>
        <translation>导出 PNG…</translation>
    </message>
    <message>
        <source>Export SVG…</source>
        <translation>导出 SVG…</translation>
    </message>
    <message>
        <source>Export CSV…</source>
        <translation>导出 CSV…</translation>
    </message>
    <message>
        <source>Reset zoom</source>
        <translation>复位缩放</translation>
    </message>
</context>
<context>
    <name>SessionOverlay</name>
    <message>
        <source>TE sigma per position</source>
        <translation>各位置的 TE sigma</translation>
    </message>
    <message>
        <source>position</source>
        <translation>位置</translation>
    </message>
    <message>
        <source>sigma, total (arcsec)</source>
        <translation>sigma，合成（角秒）</translation>
    </message>
    <message>
        <source>Static TE: attitude error X</source>
        <translation>静态 TE：姿态误差 X</translation>
    </message>
    <message>
        <source>Static TE: attitude error Y</source>
        <translation>静态 TE：姿态误差 Y</translation>
    </message>
    <message>
        <source>Static TE: attitude error Z</source>
        <translation>静态 TE：姿态误差 Z</translation>
    </message>
    <message>
        <source>time since start (s)</source>
        <translation>自开始起的时间（s）</translation>
    </message>
    <message>
        <source>detrended error (arcsec)</source>
        <translation>去趋势误差（角秒）</translation>
    </message>
    <message>
        <source>HSFE S-curve, X axis</source>
        <translation>HSFE S 曲线，X 轴</translation>
    </message>
    <message>
        <source>sub-pixel phase (fraction of a pixel)</source>
        <translation>亚像素相位（像素的分数）</translation>
    </message>
    <message>
        <source>fitted residual (px)</source>
        <translation>拟合残差（px）</translation>
    </message>
    <message>
        <source>HSFE S-curve, Y axis</source>
        <translation>HSFE S 曲线，Y 轴</translation>
    </message>
    <message>
        <source>LSFE residual per position</source>
        <translation>各位置的 LSFE 残差</translation>
    </message>
    <message>
        <source>residual, total (arcsec)</source>
        <translation>残差，合成（角秒）</translation>
    </message>
    <message>
        <source>Lab temperature</source>
        <translation>实验室温度</translation>
    </message>
    <message>
        <source>time since the first reading (s)</source>
        <translation>自首次读数起的时间（s）</translation>
    </message>
    <message>
        <source>lab temperature (°C)</source>
        <translation>实验室温度（°C）</translation>
    </message>
</context>
<context>
    <name>SessionTimeline</name>
    <message>
        <source>done</source>
        <translation>已完成</translation>
    </message>
    <message>
        <source>skipped</source>
        <translation>已跳过</translation>
    </message>
    <message>
        <source>failed</source>
        <translation>失败</translation>
    </message>
    <message numerus="yes">
        <source>Step %1%2: %3, %n attempt(s), bench time %4 s to %5 s</source>
        <translation>
            <numerusform>步骤 %1%2：%3，尝试 %n 次，测试台时间 %4 s 至 %5 s</numerusform>
        </translation>
    </message>
    <message>
        <source>Reason: %1</source>
        <translation>原因：%1</translation>
    </message>
    <message>
        <source>Table at rotation %1°, tilt %2°</source>
        <translation>转台位置：旋转 %1°，俯仰 %2°</translation>
    </message>
    <message>
        <source>Part %1: bench time %2 s to %3 s</source>
        <translation>部分 %1：测试台时间 %2 s 至 %3 s</translation>
    </message>
    <message>
        <source>%1 s (%2 UTC), %3: %4</source>
        <translation>%1 s（%2 UTC），%3：%4</translation>
    </message>
    <message>
        <source>Ended at %1 s: %2</source>
        <translation>于 %1 s 结束：%2</translation>
    </message>
    <message>
        <source>paused</source>
        <translation>已暂停</translation>
    </message>
    <message>
        <source>Not resumed before the recording ends.</source>
        <translation>记录结束前未继续。</translation>
    </message>
    <message>
        <source>%1 s: lab %2 °C, %3 %RH, %4 hPa; sensor %5 °C; %6</source>
        <translation>%1 s：实验室 %2 °C，%3 %RH，%4 hPa；敏感器 %5 °C；%6</translation>
    </message>
    <message>
        <source>within the lab limits</source>
        <translation>在实验室限值内</translation>
    </message>
    <message>
        <source>OUT of the lab limits</source>
        <translation>超出实验室限值</translation>
    </message>
    <message>
        <source>Parts</source>
        <translation>部分</translation>
    </message>
    <message>
        <source>Steps</source>
        <translation>步骤</translation>
    </message>
    <message>
        <source>Pauses</source>
        <translation>暂停</translation>
    </message>
    <message>
        <source>Faults</source>
        <translation>故障</translation>
    </message>
    <message>
        <source>Events</source>
        <translation>事件</translation>
    </message>
    <message>
        <source>Lab</source>
        <translation>实验室</translation>
    </message>
</context>
<context>
    <name>SigmaLevel</name>
    <message>
        <source>1σ</source>
        <translation>1σ</translation>
    </message>
    <message>
        <source>3σ</source>
        <translation>3σ</translation>
    </message>
    <message>
        <source>mixed</source>
        <translation>混合</translation>
    </message>
    <message>
        <source>mean</source>
        <translation>均值</translation>
    </message>
</context>
<context>
    <name>UnitFolders</name>
    <message>
        <source>The %1 names a folder, so it may not be empty.</source>
        <translation>%1 用作文件夹名称，不能为空。</translation>
    </message>
    <message>
        <source>The %1 &quot;%2&quot; would name the folder above, not one of its own.</source>
        <translation>%1“%2”会指向上一级文件夹，而不是自己的文件夹。</translation>
    </message>
    <message>
        <source>The %1 &quot;%2&quot; is longer than %3 characters, too long for a folder name.</source>
        <translation>%1“%2”超过 %3 个字符，作为文件夹名称过长。</translation>
    </message>
    <message>
        <source>The %1 &quot;%2&quot; holds &quot;%3&quot;, which a folder name may not hold (none of / \ &lt; &gt; : &quot; | ? *).</source>
        <translation>%1“%2”含有“%3”，文件夹名称不能含有该字符（不能含 / \ &lt; &gt; : &quot; | ? * 中任何一个）。</translation>
    </message>
    <message>
        <source>The %1 &quot;%2&quot; holds a control character, which a folder name may not hold.</source>
        <translation>%1“%2”含有控制字符，文件夹名称不能含有控制字符。</translation>
    </message>
    <message>
        <source>The %1 &quot;%2&quot; starts or ends with a space, or ends with a dot, which a folder name may not.</source>
        <translation>%1“%2”以空格开头或结尾，或以点结尾，文件夹名称不允许这样。</translation>
    </message>
    <message>
        <source>model</source>
        <translation>型号</translation>
    </message>
    <message>
        <source>serial</source>
        <translation>序列号</translation>
    </message>
</context>
<context>
    <name>WorkstationSettings</name>
    <message>
        <source>%1: &quot;%2&quot; is not an existing folder</source>
        <translation>%1：“%2”不是已存在的文件夹</translation>
    </message>
    <message>
        <source>limit %1: &quot;%2&quot; is not a positive number of arcsec</source>
        <translation>限值 %1：“%2”不是正的角秒数</translation>
    </message>
    <message>
        <source>bench configuration: &quot;%1&quot; is not an existing file</source>
        <translation>测试台配置：“%1”不是已存在的文件</translation>
    </message>
    <message>
        <source>simulator profile: not set</source>
        <translation>模拟器配置：未设置</translation>
    </message>
    <message>
        <source>simulator profile: &quot;%1&quot; is not an existing file</source>
        <translation>模拟器配置：“%1”不是已存在的文件</translation>
    </message>
    <message>
        <source>simulator profile: no shipped profile &quot;%1&quot; (shipped: %2)</source>
        <translation>模拟器配置：没有随附的配置“%1”（随附：%2）</translation>
    </message>
    <message>
        <source>limit %1: no such quantity</source>
        <translation>限值 %1：没有这个量</translation>
    </message>
    <message>
        <source>limit %1: %2 is not a positive number of arcsec</source>
        <translation>限值 %1：%2 不是正的角秒数</translation>
    </message>
    <message>
        <source>sessions folder</source>
        <translation>会话文件夹</translation>
    </message>
    <message>
        <source>reports folder</source>
        <translation>报告文件夹</translation>
    </message>
    <message>
        <source>language: &quot;%1&quot; is not one of %2</source>
        <translation>语言：“%1”不是 %2 之一</translation>
    </message>
    <message>
        <source>link loss share: %1 % is not between 0 and 100 %</source>
        <translation>链路丢失比例：%1 % 不在 0 到 100 % 之间</translation>
    </message>
    <message>
        <source>operator roles: none given (an operator signs in with one)</source>
        <translation>操作员角色：未给出（操作员以其中之一登录）</translation>
    </message>
    <message>
        <source>operator roles: &quot;%1&quot; is empty or has spaces around it</source>
        <translation>操作员角色：“%1”为空或两端有空格</translation>
    </message>
    <message>
        <source>operator roles: &quot;%1&quot; is given twice</source>
        <translation>操作员角色：“%1”重复给出</translation>
    </message>
</context>
<context>
    <name>starbench::ui</name>
    <message>
        <source>TE sigma map</source>
        <translation>TE sigma 分布图</translation>
    </message>
    <message>
        <source>TE sigma map, X</source>
        <translation>TE sigma 分布图，X</translation>
    </message>
    <message>
        <source>TE sigma map, Y</source>
        <translation>TE sigma 分布图，Y</translation>
    </message>
    <message>
        <source>TE sigma per position</source>
        <translation>各位置的 TE sigma</translation>
    </message>
    <message>
        <source>TE centroid scatter</source>
        <translation>TE 质心散点图</translation>
    </message>
    <message>
        <source>HSFE residual along each route</source>
        <translation>各路径上的 HSFE 残差</translation>
    </message>
    <message>
        <source>Spot energy along each route</source>
        <translation>各路径上的光斑能量</translation>
    </message>
    <message>
        <source>HSFE S-curve, X axis</source>
        <translation>HSFE S 曲线，X 轴</translation>
    </message>
    <message>
        <source>HSFE S-curve, Y axis</source>
        <translation>HSFE S 曲线，Y 轴</translation>
    </message>
    <message>
        <source>LSFE residual map</source>
        <translation>LSFE 残差分布图</translation>
    </message>
    <message>
        <source>LSFE error vectors</source>
        <translation>LSFE 误差矢量图</translation>
    </message>
    <message>
        <source>Attitude error series</source>
        <translation>姿态误差序列</translation>
    </message>
    <message>
        <source>Lab conditions</source>
        <translation>实验室条件</translation>
    </message>
    <message>
        <source>Session OPEN: the run did not finish, its raw data carries no digest yet.</source>
        <translation>会话未关闭：测试未完成，其原始数据尚无摘要。</translation>
    </message>
    <message>
        <source>Raw data VERIFIED (SHA-256 %1).</source>
        <translation>原始数据已验证（SHA-256 %1）。</translation>
    </message>
    <message>
        <source>Raw data NOT VERIFIED: %1 (stored SHA-256 %2, computed %3). The figures below come from data that may have been changed.</source>
        <translation>原始数据未通过验证：%1（存储的 SHA-256 %2，计算值 %3）。以下指标来自可能已被修改的数据。</translation>
    </message>
    <message>
        <source>VERIFIED</source>
        <translation>已验证</translation>
    </message>
    <message>
        <source>NOT VERIFIED</source>
        <translation>未验证</translation>
    </message>
    <message>
        <source>OPEN</source>
        <translation>未关闭</translation>
    </message>
    <message>
        <source>DAMAGED</source>
        <translation>已损坏</translation>
    </message>
    <message>
        <source>PASS</source>
        <translation>合格</translation>
    </message>
    <message>
        <source>FAIL</source>
        <translation>不合格</translation>
    </message>
    <message>
        <source>no limits</source>
        <translation>无限值</translation>
    </message>
    <message>
        <source>not analysed</source>
        <translation>未分析</translation>
    </message>
    <message>
        <source>unknown</source>
        <translation>未知</translation>
    </message>
    <message>
        <source>Session OPEN and NOT VERIFIED: %1. The figures below come from data that may have been changed or lost.</source>
        <translation>会话未关闭且未通过验证：%1。以下数值所依据的数据可能已被更改或丢失。</translation>
    </message>
    <message>
        <source>%1 &quot;%2&quot; is not a date: give YYYY-MM-DD</source>
        <translation>%1“%2”不是日期：请输入 YYYY-MM-DD</translation>
    </message>
    <message>
        <source>From</source>
        <translation>起始日期</translation>
    </message>
    <message>
        <source>To</source>
        <translation>截止日期</translation>
    </message>
    <message>
        <source>The date range ends (%1) before it begins (%2)</source>
        <translation>日期范围的结束日期 (%1) 早于开始日期 (%2)</translation>
    </message>
    <message>
        <source>Detection against magnitude</source>
        <translation>探测概率与星等</translation>
    </message>
    <message>
        <source>NEA against magnitude</source>
        <translation>NEA 与星等</translation>
    </message>
    <message>
        <source>Bias X against temperature</source>
        <translation>X 偏差随温度变化</translation>
    </message>
    <message>
        <source>Bias Y against temperature</source>
        <translation>Y 偏差随温度变化</translation>
    </message>
    <message>
        <source>Error against rate</source>
        <translation>误差随角速度变化</translation>
    </message>
    <message>
        <source>Noise against rate</source>
        <translation>噪声随角速度变化</translation>
    </message>
    <message>
        <source>Tracking against rate</source>
        <translation>跟踪随角速度变化</translation>
    </message>
</context>
<context>
    <name>starbench::ui::AlignmentPage</name>
    <message>
        <source>Alignment</source>
        <translation>对准</translation>
    </message>
    <message>
        <source>Bring the star onto the principal point: jog the table, or let the camera model centre it.</source>
        <translation>将星点移到主点：点动转台，或由相机模型自动居中。</translation>
    </message>
    <message>
        <source>Centre the star</source>
        <translation>星点居中</translation>
    </message>
    <message>
        <source>Star offset from the principal point: dx %1 px, dy %2 px (%3 px)</source>
        <translation>星点相对主点的偏移：dx %1 px，dy %2 px（%3 px）</translation>
    </message>
    <message>
        <source>No star in the live view yet.</source>
        <translation>实时图像中尚无星点。</translation>
    </message>
</context>
<context>
    <name>starbench::ui::AnalysisPlotsView</name>
    <message>
        <source>TE sigma per position</source>
        <translation>各位置的 TE sigma</translation>
    </message>
    <message>
        <source>TE centroid scatter</source>
        <translation>TE 质心散点图</translation>
    </message>
    <message>
        <source>TE sigma map</source>
        <translation>TE sigma 分布图</translation>
    </message>
    <message>
        <source>Attitude error series</source>
        <translation>姿态误差序列</translation>
    </message>
    <message>
        <source>HSFE residual along each route</source>
        <translation>各路径上的 HSFE 残差</translation>
    </message>
    <message>
        <source>HSFE S-curve, X axis</source>
        <translation>HSFE S 曲线，X 轴</translation>
    </message>
    <message>
        <source>HSFE S-curve, Y axis</source>
        <translation>HSFE S 曲线，Y 轴</translation>
    </message>
    <message>
        <source>LSFE error vectors</source>
        <translation>LSFE 误差矢量图</translation>
    </message>
    <message>
        <source>LSFE residual map</source>
        <translation>LSFE 残差分布图</translation>
    </message>
    <message>
        <source>LSFE error surface</source>
        <translation>LSFE 误差曲面</translation>
    </message>
    <message>
        <source>Analysis plots appear once enough steps are recorded.</source>
        <translation>记录足够多的步骤后将显示分析图。</translation>
    </message>
    <message>
        <source>Not yet: </source>
        <translation>尚未就绪：</translation>
    </message>
    <message>
        <source>%1: cannot be drawn (%2)</source>
        <translation>%1：无法绘制（%2）</translation>
    </message>
    <message>
        <source>Final result, %1 of %2 steps recorded.</source>
        <translation>最终结果，已记录 %2 步中的 %1 步。</translation>
    </message>
    <message>
        <source>Provisional: so far, %1 of %2 steps (analysed in %3 ms).</source>
        <translation>临时结果：目前 %2 步中的 %1 步（分析用时 %3 ms）。</translation>
    </message>
    <message>
        <source>Detection against magnitude</source>
        <translation>探测概率与星等</translation>
    </message>
    <message>
        <source>NEA against magnitude</source>
        <translation>NEA 与星等</translation>
    </message>
    <message>
        <source>Bias X against temperature</source>
        <translation>X 偏差随温度变化</translation>
    </message>
    <message>
        <source>Bias Y against temperature</source>
        <translation>Y 偏差随温度变化</translation>
    </message>
    <message>
        <source>Error against rate</source>
        <translation>误差随角速度变化</translation>
    </message>
    <message>
        <source>Noise against rate</source>
        <translation>噪声随角速度变化</translation>
    </message>
    <message>
        <source>Tracking against rate</source>
        <translation>跟踪随角速度变化</translation>
    </message>
</context>
<context>
    <name>starbench::ui::ArchiveDialog</name>
    <message>
        <source>Open from the archive</source>
        <translation>从档案库打开</translation>
    </message>
    <message>
        <source>Serial</source>
        <translation>序列号</translation>
    </message>
    <message>
        <source>Model</source>
        <translation>型号</translation>
    </message>
    <message>
        <source>Procedure</source>
        <translation>测试规程</translation>
    </message>
    <message>
        <source>Search</source>
        <translation>搜索</translation>
    </message>
    <message>
        <source>Created (UTC)</source>
        <translation>创建时间 (UTC)</translation>
    </message>
    <message>
        <source>Operator</source>
        <translation>操作员</translation>
    </message>
    <message>
        <source>Bench</source>
        <translation>测试台</translation>
    </message>
    <message>
        <source>Result</source>
        <translation>结果</translation>
    </message>
    <message>
        <source>Open</source>
        <translation>打开</translation>
    </message>
    <message>
        <source>The archive cannot be read: %1</source>
        <translation>无法读取档案库：%1</translation>
    </message>
    <message>
        <source>Fetched %1</source>
        <translation>已取回 %1</translation>
    </message>
    <message>
        <source>Session %1 could not be fetched: %2</source>
        <translation>无法取回会话 %1：%2</translation>
    </message>
    <message>
        <source>Reading the archive…</source>
        <translation>正在读取档案库…</translation>
    </message>
    <message>
        <source>no limits</source>
        <translation>无限值</translation>
    </message>
    <message>
        <source>PASS</source>
        <translation>合格</translation>
    </message>
    <message>
        <source>FAIL</source>
        <translation>不合格</translation>
    </message>
    <message numerus="yes">
        <source>%n archived sessions</source>
        <translation>
            <numerusform>档案库中有 %n 个会话</numerusform>
        </translation>
    </message>
    <message>
        <source>Fetching session %1…</source>
        <translation>正在取回会话 %1…</translation>
    </message>
    <message>
        <source>From (YYYY-MM-DD)</source>
        <translation>起始日期 (YYYY-MM-DD)</translation>
    </message>
    <message>
        <source>To (YYYY-MM-DD)</source>
        <translation>截止日期 (YYYY-MM-DD)</translation>
    </message>
    <message>
        <source>Any result</source>
        <translation>任意结果</translation>
    </message>
</context>
<context>
    <name>starbench::ui::ArchiveTrendView</name>
    <message>
        <source>Figure, e.g. lsfe.x</source>
        <translation>指标，例如 lsfe.x</translation>
    </message>
    <message>
        <source>Model</source>
        <translation>型号</translation>
    </message>
    <message>
        <source>Procedure</source>
        <translation>测试规程</translation>
    </message>
    <message>
        <source>Against unit serial</source>
        <translation>按产品序列号</translation>
    </message>
    <message>
        <source>Against date</source>
        <translation>按日期</translation>
    </message>
    <message>
        <source>Show trend</source>
        <translation>显示趋势</translation>
    </message>
    <message>
        <source>Unit serial</source>
        <translation>产品序列号</translation>
    </message>
    <message>
        <source>Show the unit&apos;s history</source>
        <translation>显示该产品的历史</translation>
    </message>
    <message>
        <source>Created (UTC)</source>
        <translation>创建时间 (UTC)</translation>
    </message>
    <message>
        <source>Firmware</source>
        <translation>固件</translation>
    </message>
    <message>
        <source>Operator</source>
        <translation>操作员</translation>
    </message>
    <message>
        <source>Bench</source>
        <translation>测试台</translation>
    </message>
    <message>
        <source>Result</source>
        <translation>结果</translation>
    </message>
    <message>
        <source>The trend cannot be read: %1</source>
        <translation>无法读取趋势：%1</translation>
    </message>
    <message>
        <source>The history of %1 cannot be read: %2</source>
        <translation>无法读取 %1 的历史：%2</translation>
    </message>
    <message>
        <source>Give the figure to trend, e.g. lsfe.x</source>
        <translation>请输入要分析趋势的指标，例如 lsfe.x</translation>
    </message>
    <message>
        <source>Reading the trend of %1…</source>
        <translation>正在读取 %1 的趋势…</translation>
    </message>
    <message>
        <source>No archived session has the figure %1</source>
        <translation>档案库中没有会话包含指标 %1</translation>
    </message>
    <message numerus="yes">
        <source>%1 in %n sessions: mean %2, sample σ %3 arcsec; control limits %4 to %5 arcsec; %6 out of control</source>
        <translation>
            <numerusform>%1，共 %n 个会话：均值 %2，样本 σ %3 角秒；控制限 %4 至 %5 角秒；%6 个点失控</numerusform>
        </translation>
    </message>
    <message>
        <source>Give the unit&apos;s serial</source>
        <translation>请输入产品序列号</translation>
    </message>
    <message>
        <source>Reading the history of %1…</source>
        <translation>正在读取 %1 的历史…</translation>
    </message>
    <message>
        <source>no limits</source>
        <translation>无限值</translation>
    </message>
    <message>
        <source>PASS</source>
        <translation>合格</translation>
    </message>
    <message>
        <source>FAIL</source>
        <translation>不合格</translation>
    </message>
    <message>
        <source>(none)</source>
        <translation>（无）</translation>
    </message>
    <message numerus="yes">
        <source>%n sessions of %1, firmware %2</source>
        <translation>
            <numerusform>%1 的 %n 个会话，固件 %2</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>starbench::ui::BenchCheckPage</name>
    <message>
        <source>Bench check</source>
        <translation>测试台检查</translation>
    </message>
    <message>
        <source>Device</source>
        <translation>设备</translation>
    </message>
    <message>
        <source>Result</source>
        <translation>结果</translation>
    </message>
    <message>
        <source>Details</source>
        <translation>详情</translation>
    </message>
    <message>
        <source>Check again</source>
        <translation>重新检查</translation>
    </message>
    <message>
        <source>Checking the bench...</source>
        <translation>正在检查测试台...</translation>
    </message>
    <message>
        <source>pass</source>
        <translation>合格</translation>
    </message>
    <message>
        <source>FAIL</source>
        <translation>不合格</translation>
    </message>
    <message>
        <source>Every device passed.</source>
        <translation>所有设备均合格。</translation>
    </message>
    <message>
        <source>A device failed: clear its fault and check again.</source>
        <translation>有设备不合格：请排除故障后重新检查。</translation>
    </message>
    <message>
        <source>Every device must answer and none may be faulted; the sensor captures one frame (or, heard through its telemetry, gives one attitude) as its self-test, and its link may lose no more than the set share of frames.</source>
        <translation>每台设备都必须应答且不得有故障;敏感器拍摄一帧(若通过遥测接收,则给出一个姿态)作为自检,其链路丢失的帧比例不得超过设定值。</translation>
    </message>
</context>
<context>
    <name>starbench::ui::CameraEstimateView</name>
    <message>
        <source>Focal length</source>
        <translation>焦距</translation>
    </message>
    <message>
        <source>Principal point x</source>
        <translation>主点 x</translation>
    </message>
    <message>
        <source>Principal point y</source>
        <translation>主点 y</translation>
    </message>
    <message>
        <source>Mounting rotation about X</source>
        <translation>绕 X 轴的安装旋转</translation>
    </message>
    <message>
        <source>Mounting rotation about Y</source>
        <translation>绕 Y 轴的安装旋转</translation>
    </message>
    <message>
        <source>Mounting rotation about Z</source>
        <translation>绕 Z 轴的安装旋转</translation>
    </message>
    <message>
        <source>Parameter</source>
        <translation>参数</translation>
    </message>
    <message>
        <source>Estimate</source>
        <translation>估计值</translation>
    </message>
    <message>
        <source>Standard error</source>
        <translation>标准误差</translation>
    </message>
    <message>
        <source>Unit</source>
        <translation>单位</translation>
    </message>
    <message>
        <source>Largest correlations between the estimates</source>
        <translation>估计值之间最大的相关系数</translation>
    </message>
    <message>
        <source>Correlation</source>
        <translation>相关系数</translation>
    </message>
    <message>
        <source>No LSFE in this session&apos;s analysis: no camera was estimated.</source>
        <translation>本会话的分析中没有 LSFE：未估计相机。</translation>
    </message>
    <message>
        <source>The LSFE used the nominal camera as mounted (lsfe.estimate_camera=false).</source>
        <translation>LSFE 使用按安装状态的标称相机（lsfe.estimate_camera=false）。</translation>
    </message>
    <message>
        <source>%1 with %2 %3</source>
        <translation>%1 与 %2 %3</translation>
    </message>
    <message>
        <source>The principal point was estimated (lsfe.principal_point=%1; the grid separates it from the mounting rotation: %2).</source>
        <translation>已估计主点（lsfe.principal_point=%1；网格能将其与安装旋转区分开：%2）。</translation>
    </message>
    <message>
        <source>The principal point was held at (%1, %2) px (lsfe.principal_point=%3): the grid cannot separate it from the mounting rotation (%4), which takes up a constant offset instead.</source>
        <translation>主点固定在 (%1, %2) px（lsfe.principal_point=%3）：网格无法将其与安装旋转区分开（%4），恒定偏移改由安装旋转承担。</translation>
    </message>
    <message>
        <source>Camera estimated from the LSFE grid in %1 iterations; residual RMS %2 px before, %3 px after; condition number of the normal matrix %4. %5</source>
        <translation>相机由 LSFE 网格估计，迭代 %1 次；残差 RMS 估计前 %2 px，估计后 %3 px；法方程矩阵条件数 %4。%5</translation>
    </message>
    <message>
        <source>px</source>
        <translation>px</translation>
    </message>
    <message>
        <source>arcsec</source>
        <translation>角秒</translation>
    </message>
</context>
<context>
    <name>starbench::ui::CentroidPlot</name>
    <message>
        <source>Centroid about its reference</source>
        <translation>质心相对参考位置</translation>
    </message>
    <message>
        <source>bench time (s)</source>
        <translation>测试台时间 (s)</translation>
    </message>
    <message>
        <source>offset (px)</source>
        <translation>偏移 (px)</translation>
    </message>
    <message>
        <source>x</source>
        <translation>x</translation>
    </message>
    <message>
        <source>y</source>
        <translation>y</translation>
    </message>
    <message>
        <source>arcsec</source>
        <translation>角秒</translation>
    </message>
    <message>
        <source>show the offsets and their RMS in arcseconds instead of pixels</source>
        <translation>以角秒而非像素显示偏移及其 RMS</translation>
    </message>
    <message>
        <source>offset (arcsec)</source>
        <translation>偏移 (角秒)</translation>
    </message>
    <message>
        <source>px</source>
        <translation>px</translation>
    </message>
    <message>
        <source>RMS x %1  y %2  total %3 %4 (%5 points)</source>
        <translation>RMS x %1  y %2  合计 %3 %4（%5 个点）</translation>
    </message>
</context>
<context>
    <name>starbench::ui::ComparisonView</name>
    <message>
        <source>Select two sessions in the library and choose Compare.</source>
        <translation>在会话库中选择两个会话，然后选择“比较”。</translation>
    </message>
    <message>
        <source>Cannot compare: %1</source>
        <translation>无法比较：%1</translation>
    </message>
    <message>
        <source>A: %1</source>
        <translation>A：%1</translation>
    </message>
    <message>
        <source>B: %1</source>
        <translation>B：%1</translation>
    </message>
    <message>
        <source>Different procedures (%1, %2): only the figures both report are compared.</source>
        <translation>测试规程不同（%1、%2）：仅比较两者共有的指标。</translation>
    </message>
    <message>
        <source>B − A and B / A for every figure of both.</source>
        <translation>两者每项指标的 B − A 和 B / A。</translation>
    </message>
    <message>
        <source>At least one session is NOT VERIFIED.</source>
        <translation>至少有一个会话未通过验证。</translation>
    </message>
    <message>
        <source>Figures</source>
        <translation>指标</translation>
    </message>
    <message>
        <source>Plots overlaid</source>
        <translation>叠加图表</translation>
    </message>
    <message>
        <source>%1: cannot be drawn (%2)</source>
        <translation>%1：无法绘制（%2）</translation>
    </message>
    <message>
        <source>The two sessions have no plot in common.</source>
        <translation>两个会话没有共同的图表。</translation>
    </message>
</context>
<context>
    <name>starbench::ui::ConditionsPage</name>
    <message>
        <source>Lab conditions and unit under test</source>
        <translation>实验室条件与被测产品</translation>
    </message>
    <message>
        <source>The lab is judged against the limits the run uses; the serial number is required.</source>
        <translation>按本次测试所用的限值判定实验室条件；序列号为必填项。</translation>
    </message>
    <message>
        <source>Serial number:</source>
        <translation>序列号：</translation>
    </message>
    <message>
        <source>Model:</source>
        <translation>型号：</translation>
    </message>
    <message>
        <source>Operator:</source>
        <translation>操作员：</translation>
    </message>
    <message>
        <source>Firmware:</source>
        <translation>固件：</translation>
    </message>
    <message>
        <source>Notes:</source>
        <translation>备注：</translation>
    </message>
    <message>
        <source>Environment monitor: no reading (%1)</source>
        <translation>环境监测仪：无读数（%1）</translation>
    </message>
    <message>
        <source>Lab: %1 °C (limits %2 to %3), %4 %RH (limits %5 to %6), %7 hPa</source>
        <translation>实验室：%1 °C（限值 %2 至 %3），%4 %RH（限值 %5 至 %6），%7 hPa</translation>
    </message>
    <message>
        <source>%1: in range.</source>
        <translation>%1：在范围内。</translation>
    </message>
    <message>
        <source>%1: OUT OF RANGE: %2.</source>
        <translation>%1：超出范围：%2。</translation>
    </message>
    <message>
        <source>NAME:SERIAL, as in the archive&apos;s equipment registry</source>
        <translation>名称:序列号，与归档设备登记表一致</translation>
    </message>
    <message>
        <source>Allow expired equipment (recorded in the session)</source>
        <translation>允许使用校准过期的设备（记录在会话中）</translation>
    </message>
    <message>
        <source>Equipment:</source>
        <translation>设备：</translation>
    </message>
    <message>
        <source>Signed in as %1 (%2); File &gt; Sign in changes it.</source>
        <translation>已登录为 %1（%2）；可通过“文件 &gt; 登录”更改。</translation>
    </message>
    <message>
        <source>Nobody is signed in: File &gt; Sign in.</source>
        <translation>无人登录：请通过“文件 &gt; 登录”。</translation>
    </message>
</context>
<context>
    <name>starbench::ui::CoverageMapWidget</name>
    <message>
        <source>no LSFE points in this plan</source>
        <translation>本计划中没有 LSFE 测点</translation>
    </message>
    <message>
        <source>LSFE points per cell (%1 × %2 cells): %3 to %4</source>
        <translation>每格 LSFE 测点数（%1 × %2 格）：%3 至 %4</translation>
    </message>
</context>
<context>
    <name>starbench::ui::DetectorMapWidget</name>
    <message>
        <source>detector %1 × %2 px</source>
        <translation>探测器 %1 × %2 px</translation>
    </message>
    <message>
        <source>star (%1, %2)</source>
        <translation>星点 (%1, %2)</translation>
    </message>
</context>
<context>
    <name>starbench::ui::DeviceMonitor</name>
    <message>
        <source>Turntable</source>
        <translation>转台</translation>
    </message>
    <message>
        <source>Star simulator</source>
        <translation>星模拟器</translation>
    </message>
    <message>
        <source>Star sensor</source>
        <translation>星敏感器</translation>
    </message>
    <message>
        <source>Lab</source>
        <translation>实验室</translation>
    </message>
    <message>
        <source>waiting for the first reading</source>
        <translation>等待首个读数</translation>
    </message>
    <message>
        <source> (no answer for %1 s)</source>
        <translation>（%1 s 无应答）</translation>
    </message>
</context>
<context>
    <name>starbench::ui::DevicePanel</name>
    <message>
        <source>moving</source>
        <translation>运动中</translation>
    </message>
    <message>
        <source>settled</source>
        <translation>已稳定</translation>
    </message>
    <message>
        <source>in position</source>
        <translation>已到位</translation>
    </message>
    <message>
        <source>%1, rotation %2°, tilt %3°%4</source>
        <translation>%1，旋转 %2°，俯仰 %3°%4</translation>
    </message>
    <message>
        <source>, not homed</source>
        <translation>，未回零</translation>
    </message>
    <message>
        <source>single star</source>
        <translation>单星</translation>
    </message>
    <message>
        <source>static pattern</source>
        <translation>静态星图</translation>
    </message>
    <message>
        <source>%1, star off</source>
        <translation>%1，星点关闭</translation>
    </message>
    <message>
        <source>%1, star on, magnitude %2</source>
        <translation>%1，星点开启，星等 %2</translation>
    </message>
    <message>
        <source>%1 × %2 px, FOV %3°, exposure %4 ms</source>
        <translation>%1 × %2 px，视场 %3°，曝光 %4 ms</translation>
    </message>
    <message>
        <source>, %1 °C</source>
        <translation>，%1 °C</translation>
    </message>
    <message>
        <source>, temperature unavailable: %1</source>
        <translation>，温度不可用：%1</translation>
    </message>
    <message>
        <source>%1 °C, %2 %RH, %3 hPa</source>
        <translation>%1 °C，%2 %RH，%3 hPa</translation>
    </message>
    <message>
        <source>connected</source>
        <translation>已连接</translation>
    </message>
    <message>
        <source>degraded</source>
        <translation>降级</translation>
    </message>
    <message>
        <source>lost</source>
        <translation>已断开</translation>
    </message>
    <message>
        <source>faulted</source>
        <translation>故障</translation>
    </message>
    <message>
        <source>Bench</source>
        <translation>测试台</translation>
    </message>
    <message>
        <source>%1 s ago</source>
        <translation>%1 s 前</translation>
    </message>
    <message>
        <source>—</source>
        <translation>—</translation>
    </message>
    <message>
        <source>up, no frame yet</source>
        <translation>正常,尚无帧</translation>
    </message>
    <message>
        <source>up</source>
        <translation>正常</translation>
    </message>
    <message>
        <source>lost (%1)</source>
        <translation>丢失(%1)</translation>
    </message>
    <message>
        <source>%1: %2; %3 Hz; %4 good frames; %5 bad (check %6, length %7, cut short %8, layout %9, value %10); %11 dropped; latency p99 %12 ms</source>
        <translation>%1:%2;%3 Hz;%4 个好帧;%5 个坏帧(校验 %6,长度 %7,截断 %8,布局 %9,数值 %10);丢帧 %11;延迟 p99 %12 ms</translation>
    </message>
    <message>
        <source>Sensor link</source>
        <translation>敏感器链路</translation>
    </message>
</context>
<context>
    <name>starbench::ui::FigureComparisonModel</name>
    <message>
        <source>Quantity</source>
        <translation>物理量</translation>
    </message>
    <message>
        <source>ECSS term</source>
        <translation>ECSS 术语</translation>
    </message>
    <message>
        <source>%1 (arcsec)</source>
        <translation>%1 (arcsec)</translation>
    </message>
    <message>
        <source>Difference (arcsec)</source>
        <translation>差值 (arcsec)</translation>
    </message>
    <message>
        <source>Ratio</source>
        <translation>比值</translation>
    </message>
</context>
<context>
    <name>starbench::ui::JogController</name>
    <message>
        <source>rotation</source>
        <translation>旋转轴</translation>
    </message>
    <message>
        <source>tilt</source>
        <translation>俯仰轴</translation>
    </message>
    <message>
        <source>turntable limits unreadable, using the defaults: %1</source>
        <translation>无法读取转台限位，使用默认值：%1</translation>
    </message>
    <message>
        <source>micro-step (%1&quot;)</source>
        <translation>微步（%1&quot;）</translation>
    </message>
    <message>
        <source>one pixel (%1&quot;)</source>
        <translation>一个像素（%1&quot;）</translation>
    </message>
    <message>
        <source>0.1°</source>
        <translation>0.1°</translation>
    </message>
    <message>
        <source>1°</source>
        <translation>1°</translation>
    </message>
    <message>
        <source>%1 refused: %2</source>
        <translation>%1 被拒绝：%2</translation>
    </message>
    <message>
        <source>jog %1 by %2°</source>
        <translation>点动%1 %2°</translation>
    </message>
    <message>
        <source>move to rotation %1°, tilt %2°</source>
        <translation>移动到旋转 %1°，俯仰 %2°</translation>
    </message>
    <message>
        <source>the target is not a number</source>
        <translation>目标值不是数字</translation>
    </message>
    <message>
        <source>target outside the soft limits (rotation %1..%2°, tilt %3..%4°)</source>
        <translation>目标超出软限位（旋转 %1..%2°，俯仰 %3..%4°）</translation>
    </message>
    <message>
        <source>no camera model for this sensor: %1</source>
        <translation>该敏感器没有相机模型：%1</translation>
    </message>
    <message>
        <source>pixel (%1, %2) is not on the %3 x %4 px detector</source>
        <translation>像素 (%1, %2) 不在 %3 x %4 px 探测器上</translation>
    </message>
    <message>
        <source>star on pixel (%1, %2)</source>
        <translation>星点移到像素 (%1, %2)</translation>
    </message>
    <message>
        <source>%1: table to rotation %2°, tilt %3°</source>
        <translation>%1：转台转到旋转 %2°，俯仰 %3°</translation>
    </message>
    <message>
        <source>star on the principal point</source>
        <translation>星点移到主点</translation>
    </message>
    <message>
        <source>star on the chosen pixel</source>
        <translation>星点移到所选像素</translation>
    </message>
    <message>
        <source>no pixel chosen: click one in the live view</source>
        <translation>未选择像素：请在实时图像中点击一个像素</translation>
    </message>
    <message>
        <source>stop</source>
        <translation>停止</translation>
    </message>
    <message>
        <source>clear turntable fault</source>
        <translation>清除转台故障</translation>
    </message>
    <message>
        <source>rotation min</source>
        <translation>旋转下限</translation>
    </message>
    <message>
        <source>rotation max</source>
        <translation>旋转上限</translation>
    </message>
    <message>
        <source>tilt min</source>
        <translation>俯仰下限</translation>
    </message>
    <message>
        <source>tilt max</source>
        <translation>俯仰上限</translation>
    </message>
    <message>
        <source>at soft limit: %1</source>
        <translation>到达软限位：%1</translation>
    </message>
    <message>
        <source>EMERGENCY STOP: the table is halted and latched until a person clears the fault</source>
        <translation>紧急停止：转台已停止并锁定，须由人工清除故障</translation>
    </message>
    <message>
        <source>slew %1 %2</source>
        <translation>连续转动 %1 %2</translation>
    </message>
    <message>
        <source>the table&apos;s fault is latched (%1): a person must clear it first</source>
        <translation>转台故障已锁定（%1）：须由人员先清除</translation>
    </message>
    <message>
        <source>slew ended</source>
        <translation>连续转动结束</translation>
    </message>
    <message>
        <source>home the table to (0°, 0°)</source>
        <translation>转台回零 (0°, 0°)</translation>
    </message>
</context>
<context>
    <name>starbench::ui::JogPanel</name>
    <message>
        <source>Step</source>
        <translation>步长</translation>
    </message>
    <message>
        <source>Rotation (about sensor Y)</source>
        <translation>旋转轴（绕敏感器 Y 轴）</translation>
    </message>
    <message>
        <source>Tilt (about sensor X)</source>
        <translation>俯仰轴（绕敏感器 X 轴）</translation>
    </message>
    <message>
        <source>Go to targets</source>
        <translation>转到目标</translation>
    </message>
    <message>
        <source>target (°)</source>
        <translation>目标 (°)</translation>
    </message>
    <message>
        <source>Put the star on</source>
        <translation>将星点移到</translation>
    </message>
    <message>
        <source>the principal point</source>
        <translation>主点</translation>
    </message>
    <message>
        <source>pixel (%1, %2)</source>
        <translation>像素 (%1, %2)</translation>
    </message>
    <message>
        <source>the clicked pixel</source>
        <translation>所点击像素</translation>
    </message>
    <message>
        <source>click a pixel in the live view</source>
        <translation>请在实时图像中点击一个像素</translation>
    </message>
    <message>
        <source>Stop</source>
        <translation>停止</translation>
    </message>
    <message>
        <source>Clear fault</source>
        <translation>清除故障</translation>
    </message>
    <message>
        <source>EMERGENCY STOP</source>
        <translation>急停</translation>
    </message>
    <message>
        <source>FAULT: %1</source>
        <translation>故障：%1</translation>
    </message>
    <message>
        <source>moving</source>
        <translation>运动中</translation>
    </message>
    <message>
        <source>in position</source>
        <translation>已到位</translation>
    </message>
    <message>
        <source>limits: clear</source>
        <translation>限位：正常</translation>
    </message>
    <message>
        <source>LIMIT: %1</source>
        <translation>限位：%1</translation>
    </message>
    <message>
        <source>live angle (°); soft limits %1..%2°</source>
        <translation>实时角度（°）；软限位 %1..%2°</translation>
    </message>
    <message>
        <source>go-to target (°), 0.1° per notch; soft limits %1..%2°</source>
        <translation>定位目标（°），每格 0.1°；软限位 %1..%2°</translation>
    </message>
    <message>
        <source>Home</source>
        <translation>回零</translation>
    </message>
    <message>
        <source>both axes to the reference position (0°, 0°)</source>
        <translation>两轴回到参考位置 (0°, 0°)</translation>
    </message>
    <message>
        <source>click: one step; hold: slew until released</source>
        <translation>单击：一步；按住：连续转动直到松开</translation>
    </message>
</context>
<context>
    <name>starbench::ui::LabGaugesPanel</name>
    <message>
        <source>Lab conditions</source>
        <translation>实验室条件</translation>
    </message>
</context>
<context>
    <name>starbench::ui::LibraryPanel</name>
    <message>
        <source>Rescan</source>
        <translation>重新扫描</translation>
    </message>
    <message>
        <source>Search file, serial, model, procedure, operator</source>
        <translation>搜索文件、序列号、型号、测试规程、操作员</translation>
    </message>
    <message>
        <source>Unit serial</source>
        <translation>产品序列号</translation>
    </message>
    <message>
        <source>Any procedure</source>
        <translation>任意测试规程</translation>
    </message>
    <message>
        <source>Pass or fail</source>
        <translation>合格或不合格</translation>
    </message>
    <message>
        <source>PASS only</source>
        <translation>仅合格</translation>
    </message>
    <message>
        <source>FAIL only</source>
        <translation>仅不合格</translation>
    </message>
    <message>
        <source>From</source>
        <translation>从</translation>
    </message>
    <message>
        <source>to</source>
        <translation>至</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
    <message>
        <source>%1 sessions (scan cancelled)</source>
        <translation>%1 个会话（扫描已取消）</translation>
    </message>
    <message>
        <source>%1 sessions</source>
        <translation>%1 个会话</translation>
    </message>
    <message>
        <source>Resume…</source>
        <translation>继续…</translation>
    </message>
    <message>
        <source>The sessions folder</source>
        <translation>会话文件夹</translation>
    </message>
    <message>
        <source>Continue the selected session&apos;s run where it stopped</source>
        <translation>从停止处继续所选会话的测试</translation>
    </message>
    <message>
        <source>Select one OPEN (unfinished) session to resume its run</source>
        <translation>选择一个未关闭（未完成）的会话以继续其测试</translation>
    </message>
</context>
<context>
    <name>starbench::ui::LibraryTrendView</name>
    <message>
        <source>Figure, e.g. te_single.x</source>
        <translation>指标，例如 te_single.x</translation>
    </message>
    <message>
        <source>Unit model (empty: every model)</source>
        <translation>产品型号（留空：所有型号）</translation>
    </message>
    <message>
        <source>Against unit serial</source>
        <translation>按产品序列号</translation>
    </message>
    <message>
        <source>Against date</source>
        <translation>按日期</translation>
    </message>
    <message>
        <source>Show trend</source>
        <translation>显示趋势</translation>
    </message>
    <message>
        <source>No trend: %1</source>
        <translation>无趋势：%1</translation>
    </message>
    <message>
        <source>Left out: %1.</source>
        <translation>未计入：%1。</translation>
    </message>
    <message numerus="yes">
        <source>None of the %n session(s) read has the figure %1.</source>
        <translation>
            <numerusform>已读取的 %n 个会话都没有指标 %1。</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%1 across %n session(s): mean %2″, control limits %3″ to %4″.</source>
        <translation>
            <numerusform>%1，共 %n 个会话：均值 %2″，控制限 %3″ 至 %4″。</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Reading %n session(s)…</source>
        <translation>
            <numerusform>正在读取 %n 个会话…</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>starbench::ui::LiveAcquisition</name>
    <message>
        <source>live capture failed: %1</source>
        <translation>实时采集失败：%1</translation>
    </message>
    <message>
        <source>live view: %1</source>
        <translation>实时图像：%1</translation>
    </message>
</context>
<context>
    <name>starbench::ui::LiveViewWidget</name>
    <message>
        <source>clicked pixel (%1, %2)</source>
        <translation>所点击像素 (%1, %2)</translation>
    </message>
    <message>
        <source>X profile (ADU)</source>
        <translation>X 剖面 (ADU)</translation>
    </message>
    <message>
        <source>Y profile (ADU)</source>
        <translation>Y 剖面 (ADU)</translation>
    </message>
    <message>
        <source>waiting for the first frame</source>
        <translation>等待第一帧图像</translation>
    </message>
    <message>
        <source>click the frame to pick a pixel</source>
        <translation>点击图像以选择像素</translation>
    </message>
    <message>
        <source>Stretch</source>
        <translation>拉伸</translation>
    </message>
    <message>
        <source>frame %1: no star above the threshold</source>
        <translation>第 %1 帧：没有高于阈值的星点</translation>
    </message>
    <message>
        <source>frame   %1
x       %2 px
y       %3 px
energy  %4 ADU
peak    %5 ADU
SNR     %6
spots   %7</source>
        <translation>帧      %1
x       %2 px
y       %3 px
能量    %4 ADU
峰值    %5 ADU
SNR     %6
光斑数  %7</translation>
    </message>
    <message>
        <source>SATURATED</source>
        <translation>饱和</translation>
    </message>
    <message>
        <source>not saturated</source>
        <translation>未饱和</translation>
    </message>
    <message>
        <source>full range</source>
        <translation>全范围</translation>
    </message>
    <message>
        <source>auto-stretch</source>
        <translation>自动拉伸</translation>
    </message>
    <message>
        <source>black / white points</source>
        <translation>黑点 / 白点</translation>
    </message>
    <message>
        <source>auto-stretch: black = median - 2 sigma, white = median + k sigma of the frame, sigma = 1.4826 MAD</source>
        <translation>自动拉伸：黑点 = 中位数 − 2σ，白点 = 中位数 + kσ（整帧），σ = 1.4826 MAD</translation>
    </message>
    <message>
        <source>k </source>
        <translation>k </translation>
    </message>
    <message>
        <source>black </source>
        <translation>黑点 </translation>
    </message>
    <message>
        <source>white </source>
        <translation>白点 </translation>
    </message>
    <message>
        <source>Fit</source>
        <translation>适合窗口</translation>
    </message>
    <message>
        <source>the whole frame in the view (the wheel zooms about the cursor, a drag pans)</source>
        <translation>整帧显示在视图中（滚轮以光标为中心缩放，拖动平移）</translation>
    </message>
    <message>
        <source>1:1</source>
        <translation>1:1</translation>
    </message>
    <message>
        <source>one screen pixel per detector pixel, about the star</source>
        <translation>每个探测器像素一个屏幕像素，以星点为中心</translation>
    </message>
    <message>
        <source>Save frame as FITS…</source>
        <translation>将帧保存为 FITS…</translation>
    </message>
    <message>
        <source> ms</source>
        <translation> ms</translation>
    </message>
    <message>
        <source> e-/ADU</source>
        <translation> e-/ADU</translation>
    </message>
    <message>
        <source>Levels</source>
        <translation>色阶</translation>
    </message>
    <message>
        <source>Exposure</source>
        <translation>曝光</translation>
    </message>
    <message>
        <source>Gain</source>
        <translation>增益</translation>
    </message>
    <message>
        <source>exposure and gain: %1</source>
        <translation>曝光和增益：%1</translation>
    </message>
    <message>
        <source>peak %1 ADU
FWHM %2 px (x %3, y %4)
HFD %5 px</source>
        <translation>峰值 %1 ADU
FWHM %2 px（x %3，y %4）
HFD %5 px</translation>
    </message>
    <message>
        <source>no star profile</source>
        <translation>无星点轮廓</translation>
    </message>
</context>
<context>
    <name>starbench::ui::MainWindow</name>
    <message>
        <source>StarBench — %1</source>
        <translation>StarBench — %1</translation>
    </message>
    <message>
        <source>Turntable</source>
        <translation>转台</translation>
    </message>
    <message>
        <source>Planner</source>
        <translation>测试计划</translation>
    </message>
    <message>
        <source>Plots</source>
        <translation>图表</translation>
    </message>
    <message>
        <source>Devices</source>
        <translation>设备</translation>
    </message>
    <message>
        <source>Log</source>
        <translation>日志</translation>
    </message>
    <message>
        <source>IFOV %1&quot; (%2° / %3 px)</source>
        <translation>IFOV %1&quot;（%2° / %3 px）</translation>
    </message>
    <message>
        <source>bench ready: %1</source>
        <translation>测试台就绪：%1</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>文件(&amp;F)</translation>
    </message>
    <message>
        <source>&amp;Open session…</source>
        <translation>打开会话(&amp;O)…</translation>
    </message>
    <message>
        <source>Session &amp;library…</source>
        <translation>会话库(&amp;L)…</translation>
    </message>
    <message>
        <source>&amp;Settings…</source>
        <translation>设置(&amp;S)…</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>退出(&amp;Q)</translation>
    </message>
    <message>
        <source>&amp;Test</source>
        <translation>测试(&amp;T)</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>视图(&amp;V)</translation>
    </message>
    <message>
        <source>wizard opened: %1</source>
        <translation>已打开向导：%1</translation>
    </message>
    <message>
        <source>Open session</source>
        <translation>打开会话</translation>
    </message>
    <message>
        <source>StarBench sessions (*.starbench)</source>
        <translation>StarBench 会话 (*.starbench)</translation>
    </message>
    <message>
        <source>settings saved: the specification limits and the sessions folder apply from the next test opened; the bench and profile when StarBench next starts</source>
        <translation>设置已保存：技术指标限值和会话文件夹从下一次打开的测试起生效；测试台和配置文件在 StarBench 下次启动时生效</translation>
    </message>
    <message>
        <source>a test is already open (%1): finish or close it before starting another</source>
        <translation>已有测试打开（%1）：请先完成或关闭它，再开始新的测试</translation>
    </message>
    <message>
        <source>the bench is held by the open test (%1): its table is driven by the test until it is closed; Stop and EMERGENCY STOP still act</source>
        <translation>测试台被已打开的测试（%1）占用：在其关闭前转台由该测试控制；停止和紧急停止仍然有效</translation>
    </message>
    <message>
        <source>live view resting: the open test (%1) uses the sensor</source>
        <translation>实时视图暂停：已打开的测试（%1）正在使用敏感器</translation>
    </message>
    <message>
        <source>A test is open (%1): finish or close it first</source>
        <translation>已有测试打开（%1）：请先完成或关闭它</translation>
    </message>
    <message>
        <source>signed in: %1 (%2)</source>
        <translation>已登录：%1（%2）</translation>
    </message>
    <message>
        <source>signed out: %1</source>
        <translation>已退出登录：%1</translation>
    </message>
    <message>
        <source>Operator: %1 (%2)</source>
        <translation>操作员：%1（%2）</translation>
    </message>
    <message>
        <source>Nobody signed in</source>
        <translation>无人登录</translation>
    </message>
    <message>
        <source>&amp;Resume an open session…</source>
        <translation>继续未关闭的会话(&amp;R)…</translation>
    </message>
    <message>
        <source>Sign &amp;in…</source>
        <translation>登录(&amp;I)…</translation>
    </message>
    <message>
        <source>Sign &amp;out</source>
        <translation>退出登录(&amp;U)</translation>
    </message>
    <message>
        <source>resume %1 refused: %2</source>
        <translation>拒绝继续 %1：%2</translation>
    </message>
    <message>
        <source>a test is already open (%1): finish or close it first</source>
        <translation>已有测试打开（%1）：请先完成或关闭它</translation>
    </message>
    <message>
        <source>this workstation cannot resume sessions</source>
        <translation>本工作站无法继续会话</translation>
    </message>
    <message>
        <source>the session&apos;s procedure &quot;%1&quot; is not known</source>
        <translation>会话的规程“%1”未知</translation>
    </message>
    <message>
        <source>resumed: %1 in %2</source>
        <translation>已继续：%1，于 %2</translation>
    </message>
    <message>
        <source>Resume an open session</source>
        <translation>继续未关闭的会话</translation>
    </message>
    <message>
        <source>The session cannot be resumed: %1</source>
        <translation>无法继续该会话：%1</translation>
    </message>
    <message>
        <source>the open test (%1) holds the sensor</source>
        <translation>已打开的测试（%1）占用敏感器</translation>
    </message>
    <message>
        <source>save frame as FITS refused: no frame shown yet</source>
        <translation>保存帧为 FITS 被拒绝：尚未显示任何帧</translation>
    </message>
    <message>
        <source>frame %1 not saved: %2</source>
        <translation>帧 %1 未保存：%2</translation>
    </message>
    <message>
        <source>frame %1 saved as FITS: %2</source>
        <translation>帧 %1 已保存为 FITS：%2</translation>
    </message>
    <message>
        <source>Save frame as FITS</source>
        <translation>将帧保存为 FITS</translation>
    </message>
    <message>
        <source>FITS images (*.fits *.fit)</source>
        <translation>FITS 图像 (*.fits *.fit)</translation>
    </message>
</context>
<context>
    <name>starbench::ui::OperatorSession</name>
    <message>
        <source>Give the operator&apos;s name.</source>
        <translation>请输入操作员姓名。</translation>
    </message>
    <message>
        <source>The operator&apos;s name &quot;%1&quot; has spaces around it.</source>
        <translation>操作员姓名“%1”前后有空格。</translation>
    </message>
    <message>
        <source>The operator&apos;s name is one line.</source>
        <translation>操作员姓名只能为一行。</translation>
    </message>
    <message>
        <source>&quot;%1&quot; is not a role of this workstation (%2).</source>
        <translation>“%1”不是本工作站的角色（%2）。</translation>
    </message>
</context>
<context>
    <name>starbench::ui::ParametersPage</name>
    <message>
        <source>Parameters and dry run</source>
        <translation>参数与试运行</translation>
    </message>
    <message>
        <source>The plan is rebuilt and dry-run at every change; nothing moves until Start.</source>
        <translation>每次修改后都会重新生成计划并试运行；点击“开始”前设备不会动作。</translation>
    </message>
    <message>
        <source>Start</source>
        <translation>开始</translation>
    </message>
    <message>
        <source>%1 steps, %2 captures, estimated bench time %3, table travel %4°.</source>
        <translation>%1 步，%2 次采集，预计测试台时间 %3，转台行程 %4°。</translation>
    </message>
    <message>
        <source>Warning: %1</source>
        <translation>警告：%1</translation>
    </message>
    <message>
        <source>Static TE: %1</source>
        <translation>静态 TE：%1</translation>
    </message>
    <message>
        <source>Single-star TE: %1</source>
        <translation>单星 TE：%1</translation>
    </message>
    <message>
        <source>HSFE: %1</source>
        <translation>HSFE：%1</translation>
    </message>
    <message>
        <source>LSFE: %1</source>
        <translation>LSFE：%1</translation>
    </message>
    <message>
        <source>Side of the window in which each step first finds the star; widen it for a sensor mounted with a larger error.</source>
        <translation>每一步首次寻找星点的窗口边长；敏感器安装误差较大时请加大。</translation>
    </message>
    <message>
        <source>Acquisition window (px)</source>
        <translation>捕获窗口（像素）</translation>
    </message>
    <message>
        <source>Sensitivity: %1</source>
        <translation>灵敏度：%1</translation>
    </message>
    <message>
        <source>Angular rate: %1</source>
        <translation>角速度：%1</translation>
    </message>
    <message>
        <source>Thermal: %1</source>
        <translation>热稳定性：%1</translation>
    </message>
    <message>
        <source>Acceptance also runs</source>
        <translation>验收还运行</translation>
    </message>
</context>
<context>
    <name>starbench::ui::PhaseHistogramPlot</name>
    <message>
        <source>Sub-pixel phase of the planned positions</source>
        <translation>计划位置的亚像素相位</translation>
    </message>
    <message>
        <source>phase (px)</source>
        <translation>相位 (px)</translation>
    </message>
    <message>
        <source>positions</source>
        <translation>位置数</translation>
    </message>
    <message>
        <source>x phase</source>
        <translation>x 相位</translation>
    </message>
    <message>
        <source>y phase</source>
        <translation>y 相位</translation>
    </message>
</context>
<context>
    <name>starbench::ui::PlannerForm</name>
    <message>
        <source>Plan</source>
        <translation>计划</translation>
    </message>
    <message>
        <source>TE, static pattern</source>
        <translation>TE，静态星图</translation>
    </message>
    <message>
        <source>TE, single star</source>
        <translation>TE，单星</translation>
    </message>
    <message>
        <source>HSFE routes</source>
        <translation>HSFE 路径</translation>
    </message>
    <message>
        <source>LSFE points</source>
        <translation>LSFE 测点</translation>
    </message>
    <message>
        <source>Procedure</source>
        <translation>测试规程</translation>
    </message>
    <message>
        <source>Sensitivity ladder</source>
        <translation>灵敏度星等阶梯</translation>
    </message>
    <message>
        <source>Acceptance also runs</source>
        <translation>验收还运行</translation>
    </message>
    <message>
        <source>Rate sweeps</source>
        <translation>角速度扫描</translation>
    </message>
    <message>
        <source>Thermal profile</source>
        <translation>温度剖面</translation>
    </message>
</context>
<context>
    <name>starbench::ui::PlannerPanel</name>
    <message>
        <source>computing the plan…</source>
        <translation>正在计算计划…</translation>
    </message>
    <message>
        <source>every star step</source>
        <translation>全部星点步</translation>
    </message>
    <message>
        <source>HSFE route %1</source>
        <translation>HSFE 路径 %1</translation>
    </message>
    <message>
        <source>Detector</source>
        <translation>探测器</translation>
    </message>
    <message>
        <source>LSFE coverage</source>
        <translation>LSFE 覆盖</translation>
    </message>
    <message>
        <source>Sub-pixel phase</source>
        <translation>亚像素相位</translation>
    </message>
    <message>
        <source>no plan</source>
        <translation>无计划</translation>
    </message>
    <message>
        <source>invalid parameters:
%1</source>
        <translation>参数无效：
%1</translation>
    </message>
    <message>
        <source>Thermal profile</source>
        <translation>温度剖面</translation>
    </message>
</context>
<context>
    <name>starbench::ui::ProcedureRunWorkflow</name>
    <message>
        <source>The star simulator refused the single star: %1</source>
        <translation>星模拟器拒绝开启单星：%1</translation>
    </message>
    <message>
        <source>No star in the live view yet: light the star and wait for a frame.</source>
        <translation>实时图像中尚无星点：请点亮星点并等待一帧图像。</translation>
    </message>
    <message>
        <source>Cannot centre the star: %1</source>
        <translation>无法使星点居中：%1</translation>
    </message>
    <message>
        <source>The turntable refused the move to rotation %1°, tilt %2°.</source>
        <translation>转台拒绝移动到旋转 %1°，俯仰 %2°。</translation>
    </message>
    <message>
        <source>unknown parameter %1</source>
        <translation>未知参数 %1</translation>
    </message>
    <message>
        <source>... and %1 more</source>
        <translation>... 以及另外 %1 项</translation>
    </message>
    <message>
        <source>The dry run rejects the plan: %1</source>
        <translation>试运行未通过该计划：%1</translation>
    </message>
    <message>
        <source>The bench check has not passed.</source>
        <translation>测试台检查未通过。</translation>
    </message>
    <message>
        <source>The run did not start: %1</source>
        <translation>测试未能开始：%1</translation>
    </message>
    <message>
        <source>the acquisition window must be a whole number of pixels, got &quot;%1&quot;</source>
        <translation>捕获窗口必须是整数像素，输入为“%1”</translation>
    </message>
    <message>
        <source>the acquisition window must be between %1 and %2 px, got %3</source>
        <translation>捕获窗口必须在 %1 到 %2 像素之间，输入为 %3</translation>
    </message>
    <message>
        <source>This workstation cannot read the archive&apos;s equipment registry.</source>
        <translation>本工作站无法读取归档的设备登记表。</translation>
    </message>
    <message>
        <source>Equipment: %1</source>
        <translation>设备：%1</translation>
    </message>
    <message>
        <source>Refused at the bench check: equipment past its calibration due date: %1. Recalibrate it, or allow expired equipment to run anyway (the session records that it was allowed).</source>
        <translation>台架检查拒绝：设备已超过校准到期日：%1。请重新校准，或允许使用过期设备继续运行（会话会记录此许可）。</translation>
    </message>
    <message>
        <source>serial</source>
        <translation>序列号</translation>
    </message>
    <message>
        <source>model</source>
        <translation>型号</translation>
    </message>
    <message>
        <source>Nobody is signed in: sign in (File &gt; Sign in) before a test.</source>
        <translation>无人登录：测试前请先登录（文件 &gt; 登录）。</translation>
    </message>
    <message>
        <source>cannot create the unit&apos;s folder %1</source>
        <translation>无法创建产品文件夹 %1</translation>
    </message>
    <message>
        <source>There is no session to resume.</source>
        <translation>没有可继续的会话。</translation>
    </message>
    <message>
        <source>The run did not resume: %1</source>
        <translation>测试未能继续：%1</translation>
    </message>
    <message>
        <source>The run of unit %1 has not ended yet.</source>
        <translation>产品 %1 的测试尚未结束。</translation>
    </message>
    <message>
        <source>This wizard has made no bench check (a resumed run): open a new test for the next unit.</source>
        <translation>此向导未进行测试台检查（继续运行的测试）：请为下一个产品打开新的测试。</translation>
    </message>
</context>
<context>
    <name>starbench::ui::ProcedureWizard</name>
    <message>
        <source>Static temporal error test (te-static)</source>
        <translation>静态时间误差测试 (te-static)</translation>
    </message>
    <message>
        <source>Single-star temporal error test (te-single)</source>
        <translation>单星时间误差测试 (te-single)</translation>
    </message>
    <message>
        <source>High spatial frequency error test (hsfe)</source>
        <translation>高空间频率误差测试 (hsfe)</translation>
    </message>
    <message>
        <source>Low spatial frequency error test (lsfe)</source>
        <translation>低空间频率误差测试 (lsfe)</translation>
    </message>
    <message>
        <source>Acceptance test (all procedures)</source>
        <translation>验收测试（全部规程）</translation>
    </message>
    <message>
        <source>Abort the run?</source>
        <translation>中止测试？</translation>
    </message>
    <message>
        <source>The run is still going. Abort it? The table stops, the steps recorded so far stay in the session and the run can be resumed later.</source>
        <translation>测试仍在进行。是否中止？转台将停止，已记录的步骤保留在会话中，之后可继续运行。</translation>
    </message>
    <message>
        <source>Save the result?</source>
        <translation>保存结果？</translation>
    </message>
    <message>
        <source>The result is not saved in the session yet, so the session would be listed as not analysed. Save it before closing?</source>
        <translation>结果尚未保存到会话中，会话将被列为“未分析”。关闭前是否保存？</translation>
    </message>
    <message>
        <source>The result could not be saved: %1</source>
        <translation>无法保存结果：%1</translation>
    </message>
    <message>
        <source>%1: run started, session %2</source>
        <translation>%1：运行开始，会话 %2</translation>
    </message>
    <message>
        <source>%1: run ended: %2</source>
        <translation>%1：运行结束：%2</translation>
    </message>
    <message>
        <source>%1: result saved in %2</source>
        <translation>%1：结果已保存到 %2</translation>
    </message>
    <message>
        <source>%1: report written: %2</source>
        <translation>%1：报告已写入：%2</translation>
    </message>
    <message>
        <source>The run is still going.</source>
        <translation>测试仍在进行。</translation>
    </message>
    <message>
        <source>The result of unit %1 is not settled yet.</source>
        <translation>产品 %1 的结果尚未处理。</translation>
    </message>
    <message>
        <source>Sensitivity and limiting magnitude test (sensitivity)</source>
        <translation>灵敏度与极限星等测试（sensitivity）</translation>
    </message>
    <message>
        <source>Accuracy under angular rate test (rate)</source>
        <translation>角速度下精度测试（rate）</translation>
    </message>
    <message>
        <source>Thermal stability test, bias against temperature (thermal)</source>
        <translation>热稳定性测试，偏差随温度变化（thermal）</translation>
    </message>
</context>
<context>
    <name>starbench::ui::ReanalysisPanel</name>
    <message>
        <source>Analyse the raw data again with other options (the raw data is never changed). Double-click a value to edit it.</source>
        <translation>使用其他选项重新分析原始数据（原始数据不会被修改）。双击数值可进行编辑。</translation>
    </message>
    <message>
        <source>Option</source>
        <translation>选项</translation>
    </message>
    <message>
        <source>Value</source>
        <translation>值</translation>
    </message>
    <message>
        <source>Re-analyse</source>
        <translation>重新分析</translation>
    </message>
    <message>
        <source>Save as new result</source>
        <translation>另存为新结果</translation>
    </message>
    <message>
        <source>Re-analysis failed: %1</source>
        <translation>重新分析失败：%1</translation>
    </message>
    <message>
        <source>Saved as analysis %1 of the session.</source>
        <translation>已保存为该会话的第 %1 次分析。</translation>
    </message>
    <message>
        <source>Not saved: %1</source>
        <translation>未保存：%1</translation>
    </message>
    <message>
        <source>Original</source>
        <translation>原始</translation>
    </message>
    <message>
        <source>Re-analysis</source>
        <translation>重新分析</translation>
    </message>
    <message>
        <source>Analysing…</source>
        <translation>正在分析…</translation>
    </message>
    <message>
        <source>Saving…</source>
        <translation>正在保存…</translation>
    </message>
    <message>
        <source>The new options change no figure.</source>
        <translation>新选项未改变任何指标。</translation>
    </message>
    <message numerus="yes">
        <source>%n figure(s) differ from the original.</source>
        <translation>
            <numerusform>有 %n 项指标与原结果不同。</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>starbench::ui::ResultsPage</name>
    <message>
        <source>Results</source>
        <translation>结果</translation>
    </message>
    <message>
        <source>Figure</source>
        <translation>指标</translation>
    </message>
    <message>
        <source>ECSS term</source>
        <translation>ECSS 术语</translation>
    </message>
    <message>
        <source>Value (″)</source>
        <translation>值 (″)</translation>
    </message>
    <message>
        <source>Interval (″)</source>
        <translation>区间 (″)</translation>
    </message>
    <message>
        <source>Limit (″)</source>
        <translation>限值 (″)</translation>
    </message>
    <message>
        <source>Result</source>
        <translation>结果</translation>
    </message>
    <message>
        <source>Save result</source>
        <translation>保存结果</translation>
    </message>
    <message>
        <source>Report…</source>
        <translation>报告…</translation>
    </message>
    <message>
        <source>Session: %1</source>
        <translation>会话：%1</translation>
    </message>
    <message>
        <source>A figure is beyond its specification limit.</source>
        <translation>有指标超出规格限。</translation>
    </message>
    <message>
        <source>The result is saved in the session.</source>
        <translation>结果已保存到会话中。</translation>
    </message>
    <message>
        <source>The result could not be saved: %1</source>
        <translation>无法保存结果：%1</translation>
    </message>
    <message>
        <source>Write the report</source>
        <translation>生成报告</translation>
    </message>
    <message>
        <source>Report written: %1</source>
        <translation>报告已生成：%1</translation>
    </message>
    <message>
        <source>The report could not be written: %1</source>
        <translation>无法生成报告：%1</translation>
    </message>
    <message>
        <source>PDF report (*.pdf)</source>
        <translation>PDF 报告 (*.pdf)</translation>
    </message>
    <message>
        <source>HTML report (*.html)</source>
        <translation>HTML 报告 (*.html)</translation>
    </message>
    <message>
        <source>NOT ANALYSED</source>
        <translation>未分析</translation>
    </message>
    <message numerus="yes">
        <source>Incomplete result: %n part(s) could not be analysed; the others keep their figures.</source>
        <translation>
            <numerusform>结果不完整：有 %n 个部分无法分析，其余部分的指标保留。</numerusform>
        </translation>
    </message>
    <message>
        <source>Figures (arcsec) at the level each states, with pass/fail against the specification limits (3σ, compared with each figure&apos;s 3σ value).</source>
        <translation>各项指标（arcsec）按各自注明的级别给出，并给出相对规格限的合格/不合格判定（规格限为 3σ，与各指标的 3σ 值比较）。</translation>
    </message>
    <message>
        <source>Level</source>
        <translation>级别</translation>
    </message>
    <message>
        <source>PASS (%1 %2)</source>
        <translation>合格（%1 %2）</translation>
    </message>
    <message>
        <source>FAIL (%1 %2)</source>
        <translation>不合格（%1 %2）</translation>
    </message>
    <message>
        <source>Not measured: %1</source>
        <translation>非实测值：%1</translation>
    </message>
    <message>
        <source>PASS: every specification check passes.</source>
        <translation>合格（PASS）：所有规格检查均通过。</translation>
    </message>
    <message>
        <source>FAIL: a figure is beyond its specification limit.</source>
        <translation>不合格（FAIL）：有指标超出规格限值。</translation>
    </message>
    <message>
        <source>INCOMPLETE: a part the plan asked for is missing, so the unit has not passed.</source>
        <translation>不完整（INCOMPLETE）：计划要求的某一部分缺失，因此该产品未通过。</translation>
    </message>
    <message>
        <source>NO VERDICT: no specification limits were given, so none was asked for.</source>
        <translation>无结论（NO VERDICT）：未给出规格限值，因此不作判定。</translation>
    </message>
    <message>
        <source>Unit %1 — %2</source>
        <translation>产品 %1 — %2</translation>
    </message>
    <message numerus="yes">
        <source>%n drift warning(s):</source>
        <translation>
            <numerusform>%n 条漂移警告：</numerusform>
        </translation>
    </message>
    <message>
        <source>%1 of %2 steps valid (%3 %); a valid part needs %4 %</source>
        <translation>%2 步中 %1 步有效（%3 %）；有效的部分需要 %4 %</translation>
    </message>
    <message>
        <source>INVALID</source>
        <translation>无效</translation>
    </message>
    <message numerus="yes">
        <source>Invalid: %n part(s) rest on too few valid steps.</source>
        <translation>
            <numerusform>无效：%n 个部分的有效步骤太少。</numerusform>
        </translation>
    </message>
    <message>
        <source>Limits: %1.</source>
        <translation>限值：%1。</translation>
    </message>
    <message>
        <source>next unit&apos;s serial</source>
        <translation>下一个产品的序列号</translation>
    </message>
    <message>
        <source>Next unit</source>
        <translation>下一个产品</translation>
    </message>
    <message>
        <source>Tests another unit with the same bench, parameters and operator: only its serial is new.</source>
        <translation>用相同的测试台、参数和操作员测试另一个产品：只需新的序列号。</translation>
    </message>
    <message>
        <source>The next unit did not start: %1</source>
        <translation>下一个产品的测试未能开始：%1</translation>
    </message>
    <message>
        <source>no result</source>
        <translation>无结果</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1：%2</translation>
    </message>
    <message>
        <source>Units tested: %1</source>
        <translation>已测产品：%1</translation>
    </message>
</context>
<context>
    <name>starbench::ui::ResultsTableModel</name>
    <message>
        <source>%1 (unverified)</source>
        <translation>%1（未验证）</translation>
    </message>
    <message>
        <source>no limit</source>
        <translation>无限值</translation>
    </message>
    <message>
        <source>Figure</source>
        <translation>指标</translation>
    </message>
    <message>
        <source>Quantity</source>
        <translation>物理量</translation>
    </message>
    <message>
        <source>ECSS term</source>
        <translation>ECSS 术语</translation>
    </message>
    <message>
        <source>Value (arcsec)</source>
        <translation>值 (arcsec)</translation>
    </message>
    <message>
        <source>Confidence interval (arcsec)</source>
        <translation>置信区间 (arcsec)</translation>
    </message>
    <message>
        <source>Limit (arcsec)</source>
        <translation>限值 (arcsec)</translation>
    </message>
    <message>
        <source>Result</source>
        <translation>结果</translation>
    </message>
    <message>
        <source>%1 (against the %2 value %3)</source>
        <translation>%1（与 %2 值 %3 比较）</translation>
    </message>
    <message>
        <source>Level</source>
        <translation>级别</translation>
    </message>
    <message>
        <source>Not measured: %1</source>
        <translation>非实测值：%1</translation>
    </message>
</context>
<context>
    <name>starbench::ui::ReviewPlots</name>
    <message>
        <source>LSFE error surface, total</source>
        <translation>LSFE 误差曲面，合成</translation>
    </message>
    <message>
        <source>LSFE error surface, X</source>
        <translation>LSFE 误差曲面，X</translation>
    </message>
    <message>
        <source>LSFE error surface, Y</source>
        <translation>LSFE 误差曲面，Y</translation>
    </message>
</context>
<context>
    <name>starbench::ui::ReviewPlotsPanel</name>
    <message>
        <source>%1: cannot be drawn from this session (%2)</source>
        <translation>%1：无法根据该会话绘制（%2）</translation>
    </message>
    <message>
        <source>This session has no data to plot.</source>
        <translation>该会话没有可绘制的数据。</translation>
    </message>
</context>
<context>
    <name>starbench::ui::ReviewerController</name>
    <message>
        <source>Open a session first.</source>
        <translation>请先打开一个会话。</translation>
    </message>
    <message>
        <source>There is no re-analysis to save.</source>
        <translation>没有可保存的重新分析结果。</translation>
    </message>
    <message>
        <source>No analysed session is open to report on.</source>
        <translation>没有打开已分析的会话，无法生成报告。</translation>
    </message>
    <message>
        <source>There is no re-analysis to report on.</source>
        <translation>没有可生成报告的重新分析结果。</translation>
    </message>
</context>
<context>
    <name>starbench::ui::ReviewerWindow</name>
    <message>
        <source>StarBench session reviewer</source>
        <translation>StarBench 会话审阅器</translation>
    </message>
    <message>
        <source>Session</source>
        <translation>会话</translation>
    </message>
    <message>
        <source>Side by side</source>
        <translation>并排对比</translation>
    </message>
    <message>
        <source>Opened %1</source>
        <translation>已打开 %1</translation>
    </message>
    <message>
        <source>Opened %1 — the session is open (no digest yet)</source>
        <translation>已打开 %1 — 会话未关闭（尚无摘要）</translation>
    </message>
    <message>
        <source>Opened %1 — integrity check FAILED</source>
        <translation>已打开 %1 — 完整性检查失败</translation>
    </message>
    <message>
        <source>Cannot open the session: %1</source>
        <translation>无法打开会话：%1</translation>
    </message>
    <message>
        <source>Compared %1 with %2</source>
        <translation>已比较 %1 与 %2</translation>
    </message>
    <message>
        <source>Cannot compare: %1</source>
        <translation>无法比较：%1</translation>
    </message>
    <message>
        <source>&amp;Session</source>
        <translation>会话(&amp;S)</translation>
    </message>
    <message>
        <source>&amp;Open session file…</source>
        <translation>打开会话文件(&amp;O)…</translation>
    </message>
    <message>
        <source>Choose sessions &amp;folder…</source>
        <translation>选择会话文件夹(&amp;F)…</translation>
    </message>
    <message>
        <source>&amp;Rescan folder</source>
        <translation>重新扫描文件夹(&amp;R)</translation>
    </message>
    <message>
        <source>&amp;Compare selected sessions</source>
        <translation>比较所选会话(&amp;C)</translation>
    </message>
    <message>
        <source>&amp;Export report…</source>
        <translation>导出报告(&amp;E)…</translation>
    </message>
    <message>
        <source>Close</source>
        <translation>关闭</translation>
    </message>
    <message>
        <source>Opening %1…</source>
        <translation>正在打开 %1…</translation>
    </message>
    <message>
        <source>Comparing %1 with %2…</source>
        <translation>正在比较 %1 与 %2…</translation>
    </message>
    <message>
        <source>Report not written: %1</source>
        <translation>报告未生成：%1</translation>
    </message>
    <message>
        <source>Report written to %1</source>
        <translation>报告已生成到 %1</translation>
    </message>
    <message>
        <source>Open session</source>
        <translation>打开会话</translation>
    </message>
    <message>
        <source>StarBench sessions (*.starbench);;All files (*)</source>
        <translation>StarBench 会话 (*.starbench);;所有文件 (*)</translation>
    </message>
    <message>
        <source>Sessions folder</source>
        <translation>会话文件夹</translation>
    </message>
    <message>
        <source>Select exactly two sessions in the library to compare them (%1 selected).</source>
        <translation>请在会话库中恰好选择两个会话进行比较（已选择 %1 个）。</translation>
    </message>
    <message>
        <source>Export report</source>
        <translation>导出报告</translation>
    </message>
    <message>
        <source>HTML report (*.html);;PDF report (*.pdf)</source>
        <translation>HTML 报告 (*.html);;PDF 报告 (*.pdf)</translation>
    </message>
    <message>
        <source>Open from the &amp;archive…</source>
        <translation>从档案库打开(&amp;A)…</translation>
    </message>
    <message>
        <source>Archive &amp;trends…</source>
        <translation>档案库趋势(&amp;T)…</translation>
    </message>
    <message>
        <source>Archive trends</source>
        <translation>档案库趋势</translation>
    </message>
    <message>
        <source>Trend across the &amp;folder…</source>
        <translation>文件夹内趋势(&amp;F)…</translation>
    </message>
    <message>
        <source>this window cannot resume sessions</source>
        <translation>此窗口无法继续会话</translation>
    </message>
    <message>
        <source>Resumed %1 in its test</source>
        <translation>已在其测试中继续 %1</translation>
    </message>
    <message>
        <source>The session cannot be resumed: %1</source>
        <translation>无法继续该会话：%1</translation>
    </message>
    <message>
        <source>Resume an open session</source>
        <translation>继续未关闭的会话</translation>
    </message>
    <message>
        <source>Trend across the folder</source>
        <translation>文件夹内趋势</translation>
    </message>
</context>
<context>
    <name>starbench::ui::RunPage</name>
    <message>
        <source>running</source>
        <translation>运行中</translation>
    </message>
    <message>
        <source>paused</source>
        <translation>已暂停</translation>
    </message>
    <message>
        <source>finished</source>
        <translation>已完成</translation>
    </message>
    <message>
        <source>aborted</source>
        <translation>已中止</translation>
    </message>
    <message>
        <source>failed</source>
        <translation>失败</translation>
    </message>
    <message>
        <source>Run</source>
        <translation>运行</translation>
    </message>
    <message>
        <source>Pause and abort take effect between captures; an aborted run keeps its session and can be resumed.</source>
        <translation>暂停和中止在两次采集之间生效；中止的测试会保留其会话，并可继续运行。</translation>
    </message>
    <message>
        <source>Pause</source>
        <translation>暂停</translation>
    </message>
    <message>
        <source>Resume</source>
        <translation>继续</translation>
    </message>
    <message>
        <source>Abort</source>
        <translation>中止</translation>
    </message>
    <message>
        <source>step %1 / %2</source>
        <translation>第 %1 / %2 步</translation>
    </message>
    <message>
        <source>ETA %1 (bench time)</source>
        <translation>预计剩余 %1（测试台时间）</translation>
    </message>
    <message>
        <source>Finished: %1 steps done, %2 skipped, %3 failed; bench time %4. The session is closed.</source>
        <translation>已完成：%1 步完成，%2 步跳过，%3 步失败；测试台时间 %4。会话已关闭。</translation>
    </message>
    <message>
        <source>Analysing… every step is in; the session is being closed and analysed.</source>
        <translation>正在分析……所有步骤均已完成；正在关闭并分析会话。</translation>
    </message>
    <message>
        <source>held for a person</source>
        <translation>等待人工处理</translation>
    </message>
    <message>
        <source>Clear turntable fault</source>
        <translation>清除转台故障</translation>
    </message>
    <message>
        <source>Only once the bench is safe: clears an emergency stop or limit fault that the run may not clear itself.</source>
        <translation>仅在测试台安全后使用：清除运行本身不得清除的急停或限位故障。</translation>
    </message>
    <message>
        <source>Run held</source>
        <translation>运行已挂起</translation>
    </message>
    <message>
        <source>The run is held and waits for you:
%1

Make the bench safe and clear the cause (Clear turntable fault for an emergency stop or a limit switch), then Resume.</source>
        <translation>运行已挂起，等待您处理：
%1

请确保测试台安全并排除原因（急停或限位开关请点“清除转台故障”），然后点“继续”。</translation>
    </message>
    <message>
        <source>turntable fault cleared by the operator; resume when ready</source>
        <translation>操作员已清除转台故障；准备好后请继续</translation>
    </message>
    <message>
        <source>Part</source>
        <translation>部分</translation>
    </message>
    <message>
        <source>Status</source>
        <translation>状态</translation>
    </message>
    <message>
        <source>Progress</source>
        <translation>进度</translation>
    </message>
    <message>
        <source>Detail</source>
        <translation>详情</translation>
    </message>
    <message>
        <source>analysis</source>
        <translation>分析</translation>
    </message>
</context>
<context>
    <name>starbench::ui::SensorControls</name>
    <message>
        <source>%1 refused: %2</source>
        <translation>%1 被拒绝：%2</translation>
    </message>
    <message>
        <source>sensor exposure %1 ms</source>
        <translation>敏感器曝光 %1 ms</translation>
    </message>
    <message>
        <source>sensor gain %1 e-/ADU</source>
        <translation>敏感器增益 %1 e-/ADU</translation>
    </message>
</context>
<context>
    <name>starbench::ui::SessionLibraryModel</name>
    <message>
        <source>not a readable session</source>
        <translation>不是可读取的会话</translation>
    </message>
    <message>
        <source>File</source>
        <translation>文件</translation>
    </message>
    <message>
        <source>Unit serial</source>
        <translation>产品序列号</translation>
    </message>
    <message>
        <source>Model</source>
        <translation>型号</translation>
    </message>
    <message>
        <source>Procedure</source>
        <translation>测试规程</translation>
    </message>
    <message>
        <source>Date (UTC)</source>
        <translation>日期 (UTC)</translation>
    </message>
    <message>
        <source>Operator</source>
        <translation>操作员</translation>
    </message>
    <message>
        <source>Result</source>
        <translation>结果</translation>
    </message>
    <message>
        <source>Integrity</source>
        <translation>完整性</translation>
    </message>
</context>
<context>
    <name>starbench::ui::SessionLibraryScanner</name>
    <message>
        <source>The sessions folder %1 does not exist.</source>
        <translation>会话文件夹 %1 不存在。</translation>
    </message>
</context>
<context>
    <name>starbench::ui::SessionOverview</name>
    <message>
        <source>Identification</source>
        <translation>标识信息</translation>
    </message>
    <message>
        <source>Equipment</source>
        <translation>测试设备</translation>
    </message>
    <message>
        <source>Serial</source>
        <translation>序列号</translation>
    </message>
    <message>
        <source>Calibration due</source>
        <translation>标定有效期至</translation>
    </message>
    <message>
        <source>Quantity</source>
        <translation>物理量</translation>
    </message>
    <message>
        <source>Min</source>
        <translation>最小值</translation>
    </message>
    <message>
        <source>Mean</source>
        <translation>平均值</translation>
    </message>
    <message>
        <source>Max</source>
        <translation>最大值</translation>
    </message>
    <message>
        <source>Lab conditions</source>
        <translation>实验室条件</translation>
    </message>
    <message>
        <source>Bench</source>
        <translation>测试台</translation>
    </message>
    <message>
        <source>File</source>
        <translation>文件</translation>
    </message>
    <message>
        <source>Procedure</source>
        <translation>测试规程</translation>
    </message>
    <message>
        <source>Unit serial</source>
        <translation>产品序列号</translation>
    </message>
    <message>
        <source>Model</source>
        <translation>型号</translation>
    </message>
    <message>
        <source>Firmware</source>
        <translation>固件</translation>
    </message>
    <message>
        <source>Operator</source>
        <translation>操作员</translation>
    </message>
    <message>
        <source>Created (UTC)</source>
        <translation>创建时间 (UTC)</translation>
    </message>
    <message>
        <source>StarBench version</source>
        <translation>StarBench 版本</translation>
    </message>
    <message>
        <source>Schema version</source>
        <translation>数据格式版本</translation>
    </message>
    <message>
        <source>Steps</source>
        <translation>步数</translation>
    </message>
    <message>
        <source>Analyses stored</source>
        <translation>已存储的分析</translation>
    </message>
    <message>
        <source>Environment readings</source>
        <translation>环境读数</translation>
    </message>
    <message>
        <source>%1 over %2 s, %3 out of range</source>
        <translation>%1 条，历时 %2 s，%3 条超出范围</translation>
    </message>
    <message>
        <source>Lab temperature (°C)</source>
        <translation>实验室温度 (°C)</translation>
    </message>
    <message>
        <source>Relative humidity (%)</source>
        <translation>相对湿度 (%)</translation>
    </message>
    <message>
        <source>Pressure (hPa)</source>
        <translation>气压 (hPa)</translation>
    </message>
    <message>
        <source>Sensor temperature (°C)</source>
        <translation>敏感器温度 (°C)</translation>
    </message>
    <message>
        <source>Lab limits</source>
        <translation>实验室限值</translation>
    </message>
    <message>
        <source>%1 to %2 °C, %3 to %4 % RH</source>
        <translation>%1 至 %2 °C，%3 至 %4 % RH</translation>
    </message>
</context>
<context>
    <name>starbench::ui::SessionTimelineView</name>
    <message>
        <source>Wheel: zoom about the pointer. Drag: pan. Double click: the whole session. Click an item for its detail.</source>
        <translation>滚轮：以指针为中心缩放。拖动：平移。双击：显示整个会话。单击条目：查看详情。</translation>
    </message>
    <message>
        <source>Whole session</source>
        <translation>整个会话</translation>
    </message>
    <message>
        <source>Nothing selected.</source>
        <translation>未选择任何条目。</translation>
    </message>
    <message>
        <source>This session recorded nothing on its timeline.</source>
        <translation>此会话的时间线上没有记录。</translation>
    </message>
</context>
<context>
    <name>starbench::ui::SessionView</name>
    <message>
        <source>Overview</source>
        <translation>概览</translation>
    </message>
    <message>
        <source>Analyses stored in the session</source>
        <translation>会话中存储的分析</translation>
    </message>
    <message>
        <source>Id</source>
        <translation>编号</translation>
    </message>
    <message>
        <source>Created (UTC)</source>
        <translation>创建时间 (UTC)</translation>
    </message>
    <message>
        <source>Procedure</source>
        <translation>测试规程</translation>
    </message>
    <message>
        <source>Checks</source>
        <translation>判定</translation>
    </message>
    <message>
        <source>Options changed</source>
        <translation>修改的选项</translation>
    </message>
    <message>
        <source>Results</source>
        <translation>结果</translation>
    </message>
    <message>
        <source>Plots</source>
        <translation>图表</translation>
    </message>
    <message>
        <source>Bench time (s)</source>
        <translation>测试台时间 (s)</translation>
    </message>
    <message>
        <source>UTC</source>
        <translation>UTC</translation>
    </message>
    <message>
        <source>Level</source>
        <translation>级别</translation>
    </message>
    <message>
        <source>Text</source>
        <translation>内容</translation>
    </message>
    <message>
        <source>Events</source>
        <translation>事件</translation>
    </message>
    <message>
        <source>Lab temperature (°C)</source>
        <translation>实验室温度 (°C)</translation>
    </message>
    <message>
        <source>Humidity (%)</source>
        <translation>湿度 (%)</translation>
    </message>
    <message>
        <source>Pressure (hPa)</source>
        <translation>气压 (hPa)</translation>
    </message>
    <message>
        <source>Sensor temperature (°C)</source>
        <translation>敏感器温度 (°C)</translation>
    </message>
    <message>
        <source>In range</source>
        <translation>在范围内</translation>
    </message>
    <message>
        <source>Environment</source>
        <translation>环境</translation>
    </message>
    <message>
        <source>Re-analysis</source>
        <translation>重新分析</translation>
    </message>
    <message>
        <source>Analysis of the raw data with the options below; IFOV %1 arcsec/px.</source>
        <translation>使用以下选项对原始数据进行的分析；IFOV %1 arcsec/px。</translation>
    </message>
    <message>
        <source>These figures come from raw data that did NOT pass its integrity check; they are not a trustworthy result.</source>
        <translation>这些指标来自未通过完整性检查的原始数据，结果不可信。</translation>
    </message>
    <message>
        <source>The raw data could not be analysed: %1</source>
        <translation>无法分析原始数据：%1</translation>
    </message>
    <message>
        <source>unreadable</source>
        <translation>无法读取</translation>
    </message>
    <message>
        <source>no limits</source>
        <translation>无限值</translation>
    </message>
    <message>
        <source>all %1 PASS</source>
        <translation>全部 %1 项合格</translation>
    </message>
    <message>
        <source>%1 of %2 FAIL</source>
        <translation>%2 项中 %1 项不合格</translation>
    </message>
    <message>
        <source>yes</source>
        <translation>是</translation>
    </message>
    <message>
        <source>NO</source>
        <translation>否</translation>
    </message>
    <message>
        <source>Camera</source>
        <translation>相机</translation>
    </message>
    <message>
        <source>Timeline</source>
        <translation>时间线</translation>
    </message>
</context>
<context>
    <name>starbench::ui::SettingsDialog</name>
    <message>
        <source>Settings</source>
        <translation>设置</translation>
    </message>
    <message>
        <source>Bench</source>
        <translation>测试台</translation>
    </message>
    <message>
        <source>none: the simulated bench</source>
        <translation>无：使用仿真测试台</translation>
    </message>
    <message>
        <source>Bench configuration file</source>
        <translation>测试台配置文件</translation>
    </message>
    <message>
        <source>Simulator profile (name or JSON file)</source>
        <translation>仿真配置（名称或 JSON 文件）</translation>
    </message>
    <message>
        <source>Folders</source>
        <translation>文件夹</translation>
    </message>
    <message>
        <source>Sessions</source>
        <translation>会话</translation>
    </message>
    <message>
        <source>Reports</source>
        <translation>报告</translation>
    </message>
    <message>
        <source>English</source>
        <translation>English</translation>
    </message>
    <message>
        <source>Chinese (simplified)</source>
        <translation>简体中文</translation>
    </message>
    <message>
        <source>Language</source>
        <translation>语言</translation>
    </message>
    <message>
        <source>Specification limits (3σ, arcsec; empty: none)</source>
        <translation>规格限（3σ，arcsec；留空：无）</translation>
    </message>
    <message>
        <source>…</source>
        <translation>…</translation>
    </message>
    <message>
        <source>Choose a folder</source>
        <translation>选择文件夹</translation>
    </message>
    <message>
        <source>Choose a bench configuration</source>
        <translation>选择测试台配置</translation>
    </message>
    <message>
        <source>Bench configuration (*.json)</source>
        <translation>测试台配置 (*.json)</translation>
    </message>
    <message>
        <source>Largest share of bad or dropped frames of the sensor&apos;s link</source>
        <translation>敏感器链路坏帧或丢帧的最大比例</translation>
    </message>
    <message>
        <source>The roles an operator signs in with, separated by commas</source>
        <translation>操作员登录时可选的角色，以逗号分隔</translation>
    </message>
    <message>
        <source>Operator roles</source>
        <translation>操作员角色</translation>
    </message>
</context>
<context>
    <name>starbench::ui::SignInDialog</name>
    <message>
        <source>Sign in</source>
        <translation>登录</translation>
    </message>
    <message>
        <source>Operator:</source>
        <translation>操作员：</translation>
    </message>
    <message>
        <source>Role:</source>
        <translation>角色：</translation>
    </message>
    <message>
        <source>Every test until you sign out records you as its operator, and its report shows you in its signature block.</source>
        <translation>在您退出登录之前，每次测试都会将您记录为操作员，其报告的签字栏中也会显示您。</translation>
    </message>
</context>
<context>
    <name>starbench::ui::Stretch</name>
    <message>
        <source>linear</source>
        <translation>线性</translation>
    </message>
    <message>
        <source>log</source>
        <translation>对数</translation>
    </message>
    <message>
        <source>false colour</source>
        <translation>伪彩色</translation>
    </message>
</context>
<context>
    <name>starbench::ui::ThermalProfilePlot</name>
    <message>
        <source>Thermal profile: the chamber&apos;s setpoint</source>
        <translation>温度剖面：温箱设定点</translation>
    </message>
    <message>
        <source>bench time (h)</source>
        <translation>测试台时间（h）</translation>
    </message>
    <message>
        <source>setpoint (°C)</source>
        <translation>设定点（°C）</translation>
    </message>
    <message>
        <source>settling (estimated)</source>
        <translation>稳定过程（估计）</translation>
    </message>
    <message>
        <source>measuring</source>
        <translation>测量中</translation>
    </message>
</context>
<context>
    <name>starbench::ui::TimelineCanvas</name>
    <message>
        <source>bench s</source>
        <translation>测试台 s</translation>
    </message>
</context>
<context>
    <name>starbench::ui::WizardRun</name>
    <message>
        <source>Recording failed: %1. The steps committed so far are in %2.</source>
        <translation>记录失败：%1。已提交的步骤保存在 %2 中。</translation>
    </message>
    <message>
        <source>Analysis failed: %1</source>
        <translation>分析失败：%1</translation>
    </message>
    <message>
        <source>Could not close the session: %1</source>
        <translation>无法关闭会话：%1</translation>
    </message>
    <message>
        <source>The run stopped: %1. The session is kept; continue it with: starbench run --resume %2</source>
        <translation>测试已停止：%1。会话已保留；可用以下命令继续：starbench run --resume %2</translation>
    </message>
    <message>
        <source>%1: a report is .pdf or .html</source>
        <translation>%1：报告须为 .pdf 或 .html 格式</translation>
    </message>
    <message>
        <source>no run has started</source>
        <translation>尚未开始运行</translation>
    </message>
    <message>
        <source>clearing the turntable fault failed: %1</source>
        <translation>清除转台故障失败：%1</translation>
    </message>
    <message>
        <source>%1 after the clear: clear it at the controller</source>
        <translation>清除后仍为%1：请在控制器上清除</translation>
    </message>
    <message>
        <source>%1 (%2)</source>
        <translation>%1（%2）</translation>
    </message>
    <message numerus="yes">
        <source>%n set in Settings</source>
        <translation>
            <numerusform>%n 项在设置中设定</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>starbench::ui::WorkstationShell</name>
    <message>
        <source>no translation for language &quot;%1&quot;; the language stays as it is</source>
        <translation>语言“%1”没有翻译；保持当前语言</translation>
    </message>
    <message>
        <source>the new language applies once the test wizard is closed</source>
        <translation>新语言将在测试向导关闭后生效</translation>
    </message>
    <message>
        <source>language: %1</source>
        <translation>语言：%1</translation>
    </message>
</context>
</TS>
